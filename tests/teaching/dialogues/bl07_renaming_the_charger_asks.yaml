# Renaming asks first ("no" keeps the charger); the learned recharge needs unlocked brakes, which
# the planner provides after a restart.
domain: bell
script: |
  this is the charger
  @place robot 2 6
  @unlock brakes
  this is the charger
  no
  recharge
  drive to the charger
  lock your brakes
  try
  yes
expect:
  position: {robot: [1, 1]}
  holds: ["locked(brakes)"]
after_restart:
  script: |
    @place robot 8 8
    recharge
  expect:
    position: {robot: [1, 1]}
    holds: ["locked(brakes)"]
    asks: []
