# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: toggle
methods:
- label: toggle
  params:
  - name: x
    type: object
  preconditions: []
  effects: []
  doc: Switch a thing on.
  learned: false
  steps:
  - turn_on(?x)
