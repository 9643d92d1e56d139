# "forget the last lesson" (confirmed) removes the method just learned, also after a restart.
domain: tabletop
methods: examples
script: |
  @spawn block color=red on=table
  shelve the block
  pick it up
  put it in the box
  try
  yes
  forget the last lesson
  yes
expect:
  holds: ["in(block_1, box)"]
  not_learned: [shelve]
after_restart:
  script: |
    @spawn block color=green on=table
    shelve the green block
    never mind
  expect:
    holds: ["on(block_1, table)"]
    asks: ["How do I shelve the green block?"]
