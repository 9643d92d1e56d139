# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: fetch
methods:
- label: fetch
  params:
  - name: x
    type: thing
  preconditions: []
  effects: []
  doc: The same as pick up.
  learned: false
  steps:
  - pick_up(?x)
- label: fetch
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
