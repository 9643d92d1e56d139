# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: hand_to
methods:
- label: hand_to
  params:
  - name: x
    type: portable
  - name: p
    type: person
  preconditions: []
  effects: []
  doc: 'Bring a thing to the person: fetch it (the person is where the robot started, not a place it can drive to).'
  learned: false
  steps:
  - pick_up(?x)
