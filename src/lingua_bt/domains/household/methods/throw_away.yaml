# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: throw_away
methods:
- label: throw_away
  params:
  - name: x
    type: portable
  preconditions: []
  effects: []
  doc: Put a thing in the garbage bin.
  learned: false
  steps:
  - put_in(?x, garbage bin)
