# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: switch_on
methods:
- label: switch_on
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as turn on.
  learned: false
  steps:
  - turn_on(?x)
