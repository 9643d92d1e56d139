# A new verb taught from known methods; the container is a parameter although only the bin was used.
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table
  @spawn block color=green on=table
  drop the red block into the bin
  pick it up
  put it in the bin
  try
  yes
expect:
  holds: ["in(block_1, bin)", "on(block_2, table)"]
after_restart:
  script: |
    @spawn block color=yellow on=table
    drop the yellow block into the box
  expect:
    holds: ["in(block_1, box)"]
    asks: []
