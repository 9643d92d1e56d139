# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: heat_on
methods:
- label: heat_on
  params:
  - name: x
    type: portable
  - name: y
    type: thing
  preconditions:
  - - graspable
    - ?x
  effects: []
  doc: 'Heat a thing on a stove or burner: put it there, light it.'
  learned: false
  steps:
  - put_on(?x, ?y)
  - turn_on(?y)
- label: heat_on
  params:
  - name: x
    type: content
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: 'Heat a content on a stove: in the pot, filled first if it holds none.'
  learned: false
  steps:
  - fill_with(pot, ?x)
  - heat_on(pot, ?y)
