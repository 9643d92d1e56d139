# Forgetting pick_up while put_away uses it: the robot names put_away and asks; "no" keeps both.
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table
  put the block away
  pick it up
  put it in the bin
  try
  yes
  forget how to pick up the block
  no
expect:
  holds: ["in(block_1, bin)"]
  said: ["put"]
  learned: [put_away]
after_restart:
  script: |
    @spawn block color=green on=table
    put the green block away
  expect:
    holds: ["in(block_1, bin)"]
    asks: []
