# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: fill_up_with
methods:
- label: fill_up_with
  params:
  - name: x
    type: thing
  - name: w
    type: thing
  preconditions: []
  effects: []
  doc: The same as fill with.
  learned: false
  steps:
  - fill_with(?x, ?w)
