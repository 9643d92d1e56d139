# "undo that" drops the step just given, and is never learned as a method of its own.
domain: tabletop
script: |
  @spawn block color=red on=table
  pick up the block
  open your gripper
  move to the box
  undo that
  move to the block
  close your gripper
  move home
  try
  yes
expect:
  holds: ["holding(gripper, block_1)"]
  learned: [pick_up]
  not_learned: [undo]
after_restart:
  script: |
    @spawn block color=green on=table
    pick up the green block
    how do you pick up the block?
  expect:
    holds: ["holding(gripper, block_1)"]
    asks: []
    not_said: ["box"]
