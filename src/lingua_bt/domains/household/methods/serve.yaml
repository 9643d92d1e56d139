# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: serve
methods:
- label: serve
  params:
  - name: x
    type: portable
  preconditions: []
  effects: []
  doc: 'Serve a thing: put it on the table.'
  learned: false
  steps:
  - put_on(?x, table)
