# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: drop
methods:
- label: drop
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as put down.
  learned: false
  steps:
  - put_down(?x)
