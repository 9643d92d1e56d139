# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: warm
methods:
- label: warm
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as heat.
  learned: false
  steps:
  - heat(?x)
