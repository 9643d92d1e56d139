# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: put_down
methods:
- label: put_down
  params:
  - name: x
    type: portable
  preconditions: []
  effects: []
  doc: Put down what the robot holds.
  learned: false
  steps:
  - release(?x)
