# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: scoop
methods:
- label: scoop
  params:
  - name: x
    type: ice cream
  preconditions: []
  effects: []
  doc: Scoop ice cream with the spoon.
  learned: false
  steps:
  - scoop(spoon, ?x)
