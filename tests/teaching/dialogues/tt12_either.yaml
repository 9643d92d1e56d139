# "either" lets the robot choose; the lesson is learned on the one it chose.
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table
  @spawn block color=blue on=table
  fetch the block
  either
  pick it up
  try
  yes
expect:
  holds_one_of: ["holding(gripper, block_1)", "holding(gripper, block_2)"]
after_restart:
  script: |
    @spawn block color=green on=table
    fetch the green block
  expect:
    holds: ["holding(gripper, block_1)"]
    asks: []
