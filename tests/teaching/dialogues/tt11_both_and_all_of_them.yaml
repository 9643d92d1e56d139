# "both" / "all of them" answer a which-question by doing the task for every candidate.
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table
  @spawn block color=blue on=table
  @spawn block color=green on=table
  store the red block
  pick it up
  put it in the box
  try
  yes
  store the block
  both
expect:
  holds: ["in(block_1, box)", "in(block_2, box)", "in(block_3, box)"]
after_restart:
  script: |
    @spawn block color=yellow on=table
    @spawn block color=purple on=table
    store the block
    all of them
  expect:
    holds: ["in(block_1, box)", "in(block_2, box)"]
