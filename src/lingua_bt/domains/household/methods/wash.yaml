# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: wash
methods:
- label: wash
  params:
  - name: x
    type: portable
  preconditions: []
  effects: []
  doc: Wash a thing under the tap.
  learned: false
  steps:
  - put_on(?x, sink)
  - turn_on(sink)
