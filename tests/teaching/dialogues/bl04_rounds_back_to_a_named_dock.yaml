# A named place in the bell world persists; the lesson rings and comes back to it.
domain: bell
script: |
  this is the dock
  patrol
  ring the bell
  drive to the dock
  try
  yes
expect:
  holds: ["rung(bell)", "at(robot, dock)"]
  said: ["OK, this is the dock."]
after_restart:
  script: |
    @place robot 4 2
    @place bell 7 7
    patrol
  expect:
    holds: ["rung(bell)", "at(robot, dock)"]
    position: {robot: [1, 1]}
    asks: []
