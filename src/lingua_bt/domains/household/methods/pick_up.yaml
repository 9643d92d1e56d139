# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: pick_up
methods:
- label: pick_up
  params:
  - name: x
    type: portable
  preconditions:
  - - graspable
    - ?x
  effects:
  - - holding
    - robot
    - ?x
  doc: Pick a thing up.
  learned: false
  steps:
  - grasp(?x)
- label: pick_up
  params:
  - name: x
    type: content
  preconditions: []
  effects: []
  doc: Pick up what holds a content ("the coffee" is the mug with the coffee).
  learned: false
  steps:
  - grasp(?x)
