# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: move_to
methods:
- label: move_to
  params:
  - name: x
    type: thing
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: The same as put on.
  learned: false
  steps:
  - put_on(?x, ?y)
- label: move_to
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as go to.
  learned: false
  steps:
  - go_to(?x)
