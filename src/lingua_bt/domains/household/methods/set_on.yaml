# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: set_on
methods:
- label: set_on
  params:
  - name: x
    type: thing
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: The same as put on.
  learned: false
  steps:
  - put_on(?x, ?y)
