# "walk to" taught with the garden drives to the shed and, after a restart, back to the garden.
domain: patrol
script: |
  @place robot 3 3
  this is the garden
  @place robot 7 3
  this is the shed
  @place robot 5 8
  walk to the garden
  drive to the garden
  try
  yes
  walk to the shed
expect:
  holds: ["at(robot, shed)"]
after_restart:
  script: |
    @place robot 1 8
    walk to the garden
  expect:
    holds: ["at(robot, garden)"]
    asks: []
