# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: pour_in
methods:
- label: pour_in
  params:
  - name: x
    type: portable
  - name: y
    type: object
  preconditions: []
  effects: []
  doc: Pour what one thing holds into another (holding both).
  learned: false
  steps:
  - pour(?x, ?y)
- label: pour_in
  params:
  - name: x
    type: content
  - name: y
    type: object
  preconditions:
  - - filled_with
    - ?y
    - ?x
  effects: []
  doc: Get a content into a thing.
  learned: false
  steps:
  - ready()
- label: pour_in
  params:
  - name: x
    type: ramen
  - name: y
    type: vessel
  preconditions: []
  effects: []
  doc: Add the ramen to a vessel (into a fixture it is put like any thing).
  learned: false
  steps:
  - add(?x, ?y)
- label: pour_in
  params:
  - name: x
    type: boiled egg
  - name: y
    type: vessel
  preconditions: []
  effects: []
  doc: Add the egg to a vessel.
  learned: false
  steps:
  - add(?x, ?y)
- label: pour_in
  params:
  - name: x
    type: salt
  - name: y
    type: vessel
  preconditions: []
  effects: []
  doc: Add the salt to a vessel.
  learned: false
  steps:
  - add(?x, ?y)
- label: pour_in
  params:
  - name: x
    type: ice cream
  - name: y
    type: vessel
  preconditions: []
  effects: []
  doc: Scoop ice cream into a vessel.
  learned: false
  steps:
  - put_in(?x, ?y)
