# put_in, taught on a held block, needs the block held: asked to put another block in the box,
# the robot plans to pick that one up first (with the learned pick_up), in a new situation.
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
  put the block in the bin
  move to the bin
  open your gripper
  move home
  try
  yes
expect:
  holds: ["in(block_1, bin)"]
  learned: [pick_up, put_in]
after_restart:
  script: |
    @spawn block color=green on=table
    @spawn block color=yellow on=table
    pick up the green block
    put the yellow block in the box
  expect:
    holds: ["in(block_2, box)"]
    not_holds: ["in(block_1, box)"]
    asks: []
