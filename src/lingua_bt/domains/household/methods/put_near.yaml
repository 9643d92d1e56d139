# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: put_near
methods:
- label: put_near
  params:
  - name: x
    type: portable
  - name: y
    type: object
  preconditions: []
  effects: []
  doc: Put a thing down next to another.
  learned: false
  steps:
  - keep_near(?x, ?y)
