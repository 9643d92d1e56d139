# "no, ..." replaces a step naming the wrong place; the method never mentions the kitchen.
domain: patrol
script: |
  @place robot 2 2
  this is the kitchen
  @place robot 8 2
  this is the study
  @place robot 5 5
  check on the study
  drive to the kitchen
  no, drive to the study
  try
  yes
expect:
  holds: ["at(robot, study)"]
after_restart:
  script: |
    @place robot 1 9
    check on the study
    how do you check on the study?
  expect:
    holds: ["at(robot, study)"]
    not_said: ["kitchen"]
    asks: []
