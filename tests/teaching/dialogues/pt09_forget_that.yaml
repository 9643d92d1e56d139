# "forget that" after a lesson forgets it (once confirmed); the places stay.
domain: patrol
script: |
  @place robot 2 2
  this is the kitchen
  @place robot 6 2
  this is the porch
  go to the porch
  drive to the porch
  try
  yes
  forget that
  yes
expect:
  holds: ["at(robot, porch)"]
  not_learned: [go_to]
after_restart:
  script: |
    go to the porch
    never mind
  expect:
    position: {robot: [1, 1]}
    asks: ["How do I go to the porch?"]
