# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: mix_into
methods:
- label: mix_into
  params:
  - name: x
    type: thing
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: The same as pour in.
  learned: false
  steps:
  - pour_in(?x, ?y)
