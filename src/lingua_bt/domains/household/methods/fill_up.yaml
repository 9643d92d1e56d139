# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: fill_up
methods:
- label: fill_up
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as fill.
  learned: false
  steps:
  - fill(?x)
