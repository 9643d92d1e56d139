# A step that calls the task being taught is refused with an explanation; the lesson goes on.
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table
  juggle the block
  pick it up
  juggle it
  put it in the box
  try
  yes
expect:
  holds: ["in(block_1, box)"]
after_restart:
  script: |
    @spawn block color=green on=table
    juggle the green block
  expect:
    holds: ["in(block_1, box)"]
    asks: []
