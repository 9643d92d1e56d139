# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: put_on
methods:
- label: put_on
  params:
  - name: x
    type: portable
  - name: y
    type: object
  preconditions: []
  effects: []
  doc: Put a thing on another (on a free burner of the stove).
  learned: false
  steps:
  - keep_on(?x, ?y)
- label: put_on
  params:
  - name: x
    type: boiled egg
  - name: y
    type: plate
  preconditions: []
  effects: []
  doc: Add the boiled egg onto a plate (the rule add_BoiledEgg_1).
  learned: false
  steps:
  - add(?x, ?y)
- label: put_on
  params:
  - name: x
    type: bag of chips
  - name: y
    type: bowl
  preconditions: []
  effects: []
  doc: Pour chips onto a bowl.
  learned: false
  steps:
  - pour(?x, ?y)
- label: put_on
  params:
  - name: x
    type: bag of chips
  - name: y
    type: plate
  preconditions: []
  effects: []
  doc: Pour chips onto a plate.
  learned: false
  steps:
  - pour(?x, ?y)
- label: put_on
  params:
  - name: x
    type: portable
  - name: y
    type: vessel
  preconditions: []
  effects: []
  doc: 'On a cup, a kettle or a bin: into it (it has no top to put things on).'
  learned: false
  steps:
  - put_in(?x, ?y)
- label: put_on
  params:
  - name: x
    type: portable
  - name: y
    type: plate
  preconditions: []
  effects: []
  doc: 'On a plate: on it.'
  learned: false
  steps:
  - keep_on(?x, ?y)
- label: put_on
  params:
  - name: x
    type: portable
  - name: y
    type: bowl
  preconditions: []
  effects: []
  doc: 'On a bowl: on it, as on a plate.'
  learned: false
  steps:
  - keep_on(?x, ?y)
- label: put_on
  params:
  - name: x
    type: cd
  - name: y
    type: xbox
  preconditions: []
  effects: []
  doc: A game put on the console goes into it.
  learned: false
  steps:
  - put_in(?x, ?y)
