# Issue 11's patrol: "go to" is taught inside the patrol lesson with one of three places, asked in
# the person's words in base form, and generalised (a later call drives elsewhere).
domain: patrol
script: |
  @place robot 1 1
  this is the garage
  @place robot 5 1
  this is the office
  @place robot 5 5
  this is the hallway
  patrol
  keep going to the garage, the office and the hallway
  drive to the garage
  try
  yes
  try
  yes
expect:
  holds: ["at(robot, hallway)"]
  said: ["How do I go to the garage?"]
  learned: [patrol, go_to]
after_restart:
  script: |
    @place robot 8 8
    go to the office
  expect:
    holds: ["at(robot, office)"]
    asks: []
