# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: give
methods:
- label: give
  params:
  - name: p
    type: person
  - name: x
    type: portable
  preconditions: []
  effects: []
  doc: 'Bring a thing to the person: fetch it.'
  learned: false
  steps:
  - pick_up(?x)
