# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: trash
methods:
- label: trash
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as throw away.
  learned: false
  steps:
  - throw_away(?x)
