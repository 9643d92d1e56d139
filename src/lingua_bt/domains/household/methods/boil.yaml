# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: boil
methods:
- label: boil
  params:
  - name: x
    type: content
  preconditions: []
  effects: []
  doc: 'Boil a content: fill the kettle with it, then heat the kettle.'
  learned: false
  steps:
  - fill_with(pot, ?x)
  - heat(pot)
- label: boil
  params:
  - name: x
    type: portable
  preconditions: []
  effects: []
  doc: Boil water in a thing.
  learned: false
  steps:
  - fill_with(?x, water)
  - heat(?x)
