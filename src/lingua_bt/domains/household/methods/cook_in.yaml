# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: cook_in
methods:
- label: cook_in
  params:
  - name: x
    type: portable
  - name: y
    type: microwave
  preconditions: []
  effects: []
  doc: Cook a thing in the microwave.
  learned: false
  steps:
  - microwave(?x)
- label: cook_in
  params:
  - name: x
    type: ramen
  - name: y
    type: vessel
  preconditions: []
  effects: []
  doc: 'Cook ramen in a vessel: boiling water in it, then the ramen.'
  learned: false
  steps:
  - boil_in(water, ?y)
  - put_in(?x, ?y)
