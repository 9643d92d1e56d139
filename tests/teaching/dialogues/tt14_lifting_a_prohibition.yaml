# A prohibition holds until it is lifted: "you can touch the red block now", "forget that rule".
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table
  @spawn block color=blue on=table
  do not touch the red block
  dispose of the blue block
  pick it up
  put it in the bin
  try
  yes
  dispose of the red block
  you can touch the red block now
  dispose of the red block
expect:
  holds: ["in(block_1, bin)", "in(block_2, bin)"]
after_restart:
  script: |
    @spawn block color=green on=table
    do not touch the green block
    forget that rule
    dispose of the green block
  expect:
    holds: ["in(block_1, bin)"]
    asks: []
