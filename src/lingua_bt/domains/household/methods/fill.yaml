# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: fill
methods:
- label: fill
  params:
  - name: x
    type: vessel
  preconditions: []
  effects: []
  doc: Fill a thing with water.
  learned: false
  steps:
  - fill_with(?x, water)
