# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: microwave
methods:
- label: microwave
  params:
  - name: x
    type: portable
  preconditions:
  - - graspable
    - ?x
  effects: []
  doc: Heat a thing in the microwave.
  learned: false
  steps:
  - put_in(?x, microwave)
  - turn_on(microwave)
