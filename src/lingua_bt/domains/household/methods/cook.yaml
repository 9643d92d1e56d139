# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: cook
methods:
- label: cook
  params:
  - name: x
    type: portable
  preconditions: []
  effects: []
  doc: Cook a thing on the stove.
  learned: false
  steps:
  - heat(?x)
- label: cook
  params:
  - name: x
    type: ramen
  preconditions: []
  effects: []
  doc: Cook ramen in boiling water.
  learned: false
  steps:
  - boil(water)
  - put_in(?x, pot)
- label: cook
  params:
  - name: x
    type: instant ramen
  preconditions: []
  effects: []
  doc: 'Cook instant ramen: water, then the microwave.'
  learned: false
  steps:
  - fill_with(?x, water)
  - microwave(?x)
