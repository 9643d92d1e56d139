# Naming a known place elsewhere asks first; "yes" moves it, and the move persists.
domain: patrol
script: |
  @place robot 2 2
  this is the kitchen
  @place robot 6 6
  this is the kitchen
  yes
  @place robot 1 9
  return to the kitchen
  drive to the kitchen
  try
  yes
expect:
  position: {robot: [6, 6]}
after_restart:
  script: |
    @place robot 1 1
    return to the kitchen
  expect:
    position: {robot: [6, 6]}
    asks: []
