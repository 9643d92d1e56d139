# "no, ..." mid-lesson replaces the step just given; the wrong step never reaches the method.
domain: tabletop
script: |
  @spawn block color=red on=table
  pick up the block
  open your gripper
  move to the bin
  no, move to the block
  close your gripper
  move home
  try
  yes
expect:
  holds: ["holding(gripper, block_1)"]
  learned: [pick_up]
after_restart:
  script: |
    @spawn block color=blue on=table
    pick up the blue block
    how do you pick up the block?
  expect:
    holds: ["holding(gripper, block_1)"]
    asks: []
    not_said: ["bin"]
