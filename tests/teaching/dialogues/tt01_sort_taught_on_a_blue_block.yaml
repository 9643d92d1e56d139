# The paper's lesson given on a blue block: the red branch is false during the demonstration, so it
# is recorded, not run, and asks nothing; put_in is learned when the blue branch actually runs.
domain: tabletop
script: |
  @spawn block color=blue on=table
  put the blue block away
  pick it up
  open your gripper
  move to the block
  close your gripper
  move home
  try
  yes
  if it is red put it in the bin
  if it is blue put it in the box
  try
  move to the box
  open your gripper
  move home
  try
  yes
  yes
expect:
  holds: ["in(block_1, box)"]
  not_said: ["How do I put it in the bin?", "How do I put the blue block in the bin?"]
  learned: [pick_up, put_away]
after_restart:
  script: |
    @spawn block color=red on=table
    @spawn block color=blue on=table
    @spawn block color=red on=table
    whenever you see a block on the table put it away
  expect:
    holds: ["in(block_1, bin)", "in(block_2, box)", "in(block_3, bin)"]
    asks: []
