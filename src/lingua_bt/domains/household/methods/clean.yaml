# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: clean
methods:
- label: clean
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as wash.
  learned: false
  steps:
  - wash(?x)
