# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: empty
methods:
- label: empty
  params:
  - name: x
    type: portable
  preconditions: []
  effects: []
  doc: Pour a thing out.
  learned: false
  steps:
  - pour(?x)
