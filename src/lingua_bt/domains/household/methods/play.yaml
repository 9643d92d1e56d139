# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: play
methods:
- label: play
  params:
  - name: x
    type: cd
  preconditions: []
  effects: []
  doc: 'Play a disc: into the xbox, and the tv on.'
  learned: false
  steps:
  - put_in(?x, xbox)
  - turn_on(tv)
