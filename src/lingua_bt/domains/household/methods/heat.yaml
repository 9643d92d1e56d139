# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: heat
methods:
- label: heat
  params:
  - name: x
    type: portable
  preconditions:
  - - graspable
    - ?x
  effects:
  - - hot
    - ?x
  doc: Heat a thing on the stove.
  learned: false
  steps:
  - put_on(?x, stove)
  - turn_on(stove)
