# pick_up taught on the table needs nothing about the table: after a restart it picks a block out
# of the bin.
domain: tabletop
script: |
  @spawn block color=red on=table
  pick up the block
  open your gripper
  move to the block
  close your gripper
  move home
  try
  yes
expect:
  holds: ["holding(gripper, block_1)"]
after_restart:
  script: |
    @spawn block color=blue on=bin
    pick up the blue block
  expect:
    holds: ["holding(gripper, block_1)"]
    not_holds: ["in(block_1, bin)"]
    asks: []
