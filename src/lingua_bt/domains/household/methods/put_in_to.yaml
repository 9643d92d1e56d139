# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: put_in_to
methods:
- label: put_in_to
  params:
  - name: x
    type: thing
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: The same as put in.
  learned: false
  steps:
  - put_in(?x, ?y)
