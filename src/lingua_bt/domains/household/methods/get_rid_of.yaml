# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: get_rid_of
methods:
- label: get_rid_of
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as throw away.
  learned: false
  steps:
  - throw_away(?x)
