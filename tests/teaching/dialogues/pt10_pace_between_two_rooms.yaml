# A two-word place ("the living room") is named, reloaded and used by a method without arguments.
domain: patrol
script: |
  @place robot 3 7
  this is the living room
  @place robot 7 7
  this is the bedroom
  pace
  drive to the living room then drive to the bedroom
  try
  yes
expect:
  holds: ["at(robot, bedroom)"]
  said: ["OK, this is the living room."]
after_restart:
  script: |
    @place robot 1 1
    pace
  expect:
    holds: ["at(robot, bedroom)"]
    asks: []
