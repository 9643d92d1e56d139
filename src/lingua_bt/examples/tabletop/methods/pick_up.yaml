# Hand-written example method for the tabletop arm (format 1). A learned method looks the same,
# with "learned: true" and its body as frames.
format: 1
label: pick_up
methods:
- label: pick_up
  params:
  - {name: x, type: block}
  preconditions:
  - [empty, gripper]
  effects:
  - [holding, gripper, "?x"]
  doc: Pick a block up and lift it clear of the table.
  learned: false
  words: pick up the block
  steps:
  - open(gripper)
  - move_to(?x)
  - close(gripper)
  - move_to(home)
