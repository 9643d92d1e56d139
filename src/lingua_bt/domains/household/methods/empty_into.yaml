# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: empty_into
methods:
- label: empty_into
  params:
  - name: x
    type: thing
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: The same as pour in.
  learned: false
  steps:
  - pour_in(?x, ?y)
