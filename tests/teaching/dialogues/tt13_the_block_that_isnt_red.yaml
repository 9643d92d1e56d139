# Negative descriptions: "the block that isn't red" and "the non-red block".
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table
  @spawn block color=blue on=table
  clear away the block that isn't red
  pick it up
  put it in the box
  try
  yes
expect:
  holds: ["in(block_2, box)", "on(block_1, table)"]
after_restart:
  script: |
    @spawn block color=red on=table
    @spawn block color=green on=table
    clear away the non-red block
  expect:
    holds: ["in(block_2, box)", "on(block_1, table)"]
    asks: []
