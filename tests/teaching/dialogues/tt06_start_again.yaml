# "start again" throws the collected steps away and the lesson goes on from nothing.
domain: tabletop
script: |
  @spawn block color=blue on=table
  pick up the block
  move home
  close your gripper
  start again
  open your gripper
  move to the block
  close your gripper
  move home
  try
  yes
expect:
  holds: ["holding(gripper, block_1)"]
  learned: [pick_up]
after_restart:
  script: |
    @spawn block color=red on=table
    @spawn block color=blue on=table
    pick up the red block
  expect:
    holds: ["holding(gripper, block_1)", "on(block_2, table)"]
    asks: []
