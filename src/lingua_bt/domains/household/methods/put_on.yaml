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
  words: put the pot on the stove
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
  doc: Put the egg on a plate.
  learned: false
  words: put the egg on the plate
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
  words: put chips on the bowl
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
  words: put chips on the plate
  steps:
  - pour(?x, ?y)
