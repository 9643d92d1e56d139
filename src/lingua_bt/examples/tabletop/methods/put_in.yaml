# Hand-written example method for the tabletop arm (format 1). Its first step reuses pick_up,
# which is skipped when the block is already held (pick_up's effect holds).
format: 1
label: put_in
methods:
- label: put_in
  params:
  - {name: x, type: block}
  - {name: y, type: container}
  preconditions: []
  effects:
  - [in, "?x", "?y"]
  doc: Put a block into a container.
  learned: false
  words: put the block in the bin
  steps:
  - pick_up(?x)
  - move_to(?y)
  - open(gripper)
  - move_to(home)
