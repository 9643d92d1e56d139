# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: find
methods:
- label: find
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as go to.
  learned: false
  steps:
  - go_to(?x)
