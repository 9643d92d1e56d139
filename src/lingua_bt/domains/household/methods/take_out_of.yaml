# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: take_out_of
methods:
- label: take_out_of
  params:
  - name: x
    type: thing
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: Pick a thing up (from where it is; a content, what holds it).
  learned: false
  steps:
  - pick_up(?x)
