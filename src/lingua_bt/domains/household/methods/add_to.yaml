# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: add_to
methods:
- label: add_to
  params:
  - name: x
    type: portable
  - name: y
    type: object
  preconditions: []
  effects: []
  doc: The same as pour in.
  learned: false
  steps:
  - pour_in(?x, ?y)
