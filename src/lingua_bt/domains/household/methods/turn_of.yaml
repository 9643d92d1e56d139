# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: turn_of
methods:
- label: turn_of
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as turn off.
  learned: false
  steps:
  - turn_off(?x)
