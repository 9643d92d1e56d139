# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: turn_on_to
methods:
- label: turn_on_to
  params:
  - name: x
    type: thing
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: Switch a thing on (for what it is to show).
  learned: false
  steps:
  - turn_on(?x)
