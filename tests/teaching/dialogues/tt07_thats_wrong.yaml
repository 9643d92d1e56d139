# "that's wrong, ..." replaces the last step; the method keeps the corrected container.
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table
  throw the block away
  pick it up
  put it in the box
  that's wrong, put it in the bin
  try
  yes
expect:
  holds: ["in(block_1, bin)"]
after_restart:
  script: |
    @spawn block color=green on=table
    throw the green block away
  expect:
    holds: ["in(block_1, bin)"]
    asks: []
