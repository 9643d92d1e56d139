# Taught with the box, used with the bin and another colour: both arguments are parameters.
domain: tabletop
script: |
  @spawn block color=red on=table
  place the red block in the box
  open your gripper
  move to the red block
  close your gripper
  move to the box
  open your gripper
  move home
  try
  yes
expect:
  holds: ["in(block_1, box)"]
after_restart:
  script: |
    @spawn block color=blue on=table
    place the blue block in the bin
  expect:
    holds: ["in(block_1, bin)"]
    asks: []
