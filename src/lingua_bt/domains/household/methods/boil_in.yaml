# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: boil_in
methods:
- label: boil_in
  params:
  - name: x
    type: content
  - name: y
    type: microwave
  preconditions: []
  effects: []
  doc: 'Boil a content in the microwave: in a mug.'
  learned: false
  steps:
  - fill_with(mug, ?x)
  - microwave(mug)
- label: boil_in
  params:
  - name: x
    type: portable
  - name: y
    type: microwave
  preconditions: []
  effects: []
  doc: 'Boil water in a thing in the microwave: fill it, microwave it.'
  learned: false
  steps:
  - fill_with(?x, water)
  - microwave(?x)
- label: boil_in
  params:
  - name: x
    type: content
  - name: y
    type: vessel
  preconditions: []
  effects: []
  doc: 'Boil a content in a vessel: fill it, heat it.'
  learned: false
  steps:
  - fill_with(?y, ?x)
  - heat(?y)
