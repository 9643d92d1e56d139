# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: power_on
methods:
- label: power_on
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as turn on.
  learned: false
  steps:
  - turn_on(?x)
