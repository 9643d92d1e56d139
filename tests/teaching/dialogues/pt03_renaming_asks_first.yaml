# Naming a known place elsewhere asks first; "no" leaves the kitchen where it was.
domain: patrol
script: |
  @place robot 2 2
  this is the kitchen
  @place robot 6 6
  this is the kitchen
  no
  head to the kitchen
  drive to the kitchen
  try
  yes
expect:
  position: {robot: [2, 2]}
  holds: ["at(robot, kitchen)"]
after_restart:
  script: |
    @place robot 9 1
    head to the kitchen
  expect:
    position: {robot: [2, 2]}
    asks: []
