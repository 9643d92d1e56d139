# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: prepare
methods:
- label: prepare
  params:
  - name: x
    type: ramen
  preconditions: []
  effects: []
  doc: Prepare ramen.
  learned: false
  steps:
  - cook(?x)
- label: prepare
  params:
  - name: x
    type: instant ramen
  preconditions: []
  effects: []
  doc: Prepare ramen.
  learned: false
  steps:
  - cook(?x)
