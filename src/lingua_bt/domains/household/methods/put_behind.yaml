# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: put_behind
methods:
- label: put_behind
  params:
  - name: x
    type: thing
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: The same as put near.
  learned: false
  steps:
  - put_near(?x, ?y)
