# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: toggle_off
methods:
- label: toggle_off
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as turn off.
  learned: false
  steps:
  - turn_off(?x)
