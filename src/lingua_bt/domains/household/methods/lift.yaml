# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: lift
methods:
- label: lift
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as pick up.
  learned: false
  steps:
  - pick_up(?x)
