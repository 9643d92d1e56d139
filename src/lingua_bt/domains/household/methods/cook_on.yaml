# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: cook_on
methods:
- label: cook_on
  params:
  - name: x
    type: portable
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: Cook a thing on a stove or burner.
  learned: false
  steps:
  - heat_on(?x, ?y)
