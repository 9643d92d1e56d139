# A bare property word answers "Which block?"; after a restart "the first one" picks the first
# option the question offered.
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table
  @spawn block color=green on=table
  hide the block
  red
  pick it up
  put it in the box
  try
  yes
expect:
  holds: ["in(block_1, box)", "on(block_2, table)"]
after_restart:
  script: |
    @spawn block color=blue on=table
    @spawn block color=yellow on=table
    hide the block
    the first one
  expect:
    holds: ["in(block_1, box)", "on(block_2, table)"]
    asks: ["Which block: the blue one or the yellow one?"]
