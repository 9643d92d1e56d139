# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: heat_in
methods:
- label: heat_in
  params:
  - name: x
    type: content
  - name: y
    type: thing
  preconditions: []
  effects: []
  doc: 'Heat a content in the microwave: in a mug, filled first if it holds none.'
  learned: false
  steps:
  - fill_with(mug, ?x)
  - microwave(mug)
