# "the other one" is the block not acted on last; "it" follows what was last acted on.
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table
  @spawn block color=blue on=table
  stash the red block
  pick it up
  put it in the box
  try
  yes
  stash the other one
expect:
  holds: ["in(block_1, box)", "in(block_2, box)"]
after_restart:
  script: |
    @spawn block color=green on=table
    @spawn block color=yellow on=table
    pick up the yellow block
    put it in the bin
    stash the other one
  expect:
    holds: ["in(block_2, bin)", "in(block_1, box)"]
    asks: []
