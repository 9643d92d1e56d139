# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: serve_with
methods:
- label: serve_with
  params:
  - name: x
    type: portable
  - name: y
    type: portable
  preconditions: []
  effects: []
  doc: Serve a thing with another.
  learned: false
  steps:
  - put_on(?x, table)
  - put_on(?y, table)
