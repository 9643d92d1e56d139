# A lesson whose step lists three places and uses an unknown verb: "visit" is taught on the first
# place and reused for the other two.
domain: patrol
script: |
  @place robot 1 1
  this is the door
  @place robot 9 1
  this is the window
  @place robot 5 9
  this is the desk
  inspect
  visit the door, the window and the desk
  drive to the door
  try
  yes
  try
  yes
expect:
  holds: ["at(robot, desk)"]
  said: ["How do I visit the door?"]
after_restart:
  script: |
    @place robot 5 5
    inspect
    visit the window
  expect:
    holds: ["at(robot, window)"]
    asks: []
