# Shipped household method (format 1), in the file format the robot learns into.
format: 1
label: fill_with
methods:
- label: fill_with
  params:
  - name: x
    type: vessel
  - name: w
    type: vessel
  preconditions: []
  effects: []
  doc: Fill a thing from another (a can of drink).
  learned: false
  steps:
  - pour(?w, ?x)
- label: fill_with
  params:
  - name: x
    type: vessel
  - name: w
    type: content
  preconditions:
  - - container
    - ?x
  - - available
    - ?w
  - - may_contain
    - ?x
    - ?w
  - - filled_with
    - ?x
    - ?w
  effects:
  - - filled_with
    - ?x
    - ?w
  doc: Fill a thing with a content (water from the tap or the dispenser, coffee from a cup...).
  learned: false
  steps:
  - ready()
- label: fill_with
  params:
  - name: x
    type: portable
  - name: w
    type: bag of chips
  preconditions: []
  effects: []
  doc: Fill a thing with chips.
  learned: false
  steps:
  - pour(?w, ?x)
