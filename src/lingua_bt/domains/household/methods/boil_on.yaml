# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: boil_on
methods:
- label: boil_on
  params:
  - name: x
    type: content
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: 'Boil a content on a stove: fill the pot with it, heat the pot there.'
  learned: false
  steps:
  - fill_with(pot, ?x)
  - heat_on(pot, ?y)
- label: boil_on
  params:
  - name: x
    type: portable
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: Boil water in a thing on a stove.
  learned: false
  steps:
  - fill_with(?x, water)
  - heat_on(?x, ?y)
