# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: make
methods:
- label: make
  params:
  - name: x
    type: ramen
  preconditions: []
  effects: []
  doc: Make ramen.
  learned: false
  steps:
  - cook(?x)
- label: make
  params:
  - name: x
    type: instant ramen
  preconditions: []
  effects: []
  doc: Make ramen.
  learned: false
  steps:
  - cook(?x)
