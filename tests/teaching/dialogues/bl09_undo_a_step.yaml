# "undo that" drops the last step of a bell lesson and is never saved as a method.
domain: bell
script: |
  wander
  drive to the bell
  undo that
  unlock your brakes
  drive to the bell
  try
  yes
expect:
  holds: ["at(robot, bell)"]
  not_learned: [undo]
after_restart:
  script: |
    @place bell 8 2
    wander
  expect:
    holds: ["at(robot, bell)"]
    asks: []
