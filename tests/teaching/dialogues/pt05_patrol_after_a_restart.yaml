# The paper's patrol, run after a restart from another starting place: the places were saved.
domain: patrol
script: |
  @place robot 2 2
  this is the kitchen
  @place robot 2 6
  this is the lounge
  patrol
  repeatedly drive to the kitchen and the lounge
  try
  yes
expect:
  holds: ["at(robot, lounge)"]
  learned: [patrol]
after_restart:
  script: |
    @place robot 2 4
    patrol for 1 minute
  expect:
    on_segment: [robot, kitchen, lounge]
    not_said: ["can't see"]
    asks: []
