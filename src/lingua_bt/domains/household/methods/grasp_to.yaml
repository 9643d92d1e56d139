# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: grasp_to
methods:
- label: grasp_to
  params:
  - name: x
    type: portable
  preconditions: []
  effects: []
  doc: The same as pick up.
  learned: false
  steps:
  - pick_up(?x)
