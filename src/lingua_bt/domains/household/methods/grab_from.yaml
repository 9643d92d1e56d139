# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: grab_from
methods:
- label: grab_from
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
