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
  doc: Boil water in the pot.
  learned: false
  words: boil the water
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
  words: boil the pot
  steps:
  - fill_with(?x, water)
  - heat(?x)
