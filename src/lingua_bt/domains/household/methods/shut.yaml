# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: shut
methods:
- label: shut
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as close.
  learned: false
  steps:
  - close(?x)
