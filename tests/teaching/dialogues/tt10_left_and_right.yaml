# Two blocks that look the same are told apart by position (the arm looks along +x: left is +y).
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table at=0.0,0.2
  @spawn block color=red on=table at=0.0,-0.2
  discard the block
  the left one
  pick it up
  put it in the bin
  try
  yes
expect:
  holds: ["in(block_1, bin)", "on(block_2, table)"]
after_restart:
  script: |
    @spawn block color=blue on=table at=0.1,0.25
    @spawn block color=blue on=table at=0.1,-0.25
    discard the block
    the right one
  expect:
    holds: ["in(block_2, bin)", "on(block_1, table)"]
