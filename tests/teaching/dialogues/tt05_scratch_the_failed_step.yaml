# A try fails at a step; "scratch that" drops the failed step, new steps are added, "try" goes on.
domain: tabletop
script: |
  @spawn block color=red on=table
  pick up the block
  open your gripper
  move to the ball
  try
  scratch that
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
    @spawn block color=yellow on=table
    pick up the block
    how do you pick up the block?
  expect:
    holds: ["holding(gripper, block_1)"]
    asks: []
    not_said: ["ball"]
