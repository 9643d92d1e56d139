# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: wait_for
methods:
- label: wait_for
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: Wait a moment.
  learned: false
  steps:
  - wait()
