# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: put_in
methods:
- label: put_in
  params:
  - name: x
    type: portable
  - name: y
    type: object
  preconditions: []
  effects: []
  doc: Put a thing into another (fetching it, and opening the other, first).
  learned: false
  steps:
  - keep_in(?x, ?y)
- label: put_in
  params:
  - name: x
    type: cd
  - name: y
    type: xbox
  preconditions: []
  effects:
  - - in
    - ?x
    - ?y
  doc: Put a disc into the console.
  learned: false
  steps:
  - insert(?x, ?y)
- label: put_in
  params:
  - name: x
    type: ice cream
  - name: y
    type: vessel
  preconditions: []
  effects: []
  doc: Scoop ice cream into a vessel with the spoon.
  learned: false
  steps:
  - scoop(spoon, ?x)
  - add(ice cream scoop, ?y)
- label: put_in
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
- label: put_in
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
- label: put_in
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
- label: put_in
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
  doc: Get a content (water, coffee...) into a thing, however it can be done.
  learned: false
  steps:
  - ready()
- label: put_in
  params:
  - name: x
    type: bag of chips
  - name: y
    type: bowl
  preconditions: []
  effects: []
  doc: Pour chips into a bowl.
  learned: false
  steps:
  - pour(?x, ?y)
- label: put_in
  params:
  - name: x
    type: bag of chips
  - name: y
    type: plate
  preconditions: []
  effects: []
  doc: Pour chips into a plate.
  learned: false
  steps:
  - pour(?x, ?y)
