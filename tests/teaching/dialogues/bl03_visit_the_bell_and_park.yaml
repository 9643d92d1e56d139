# A method with an argument ("the bell" becomes a parameter of type fixture) that ends braked.
domain: bell
script: |
  visit the bell
  unlock your brakes
  drive to the bell
  lock your brakes
  try
  yes
expect:
  holds: ["at(robot, bell)", "locked(brakes)"]
after_restart:
  script: |
    @place robot 9 9
    @place bell 3 2
    visit the bell
  expect:
    holds: ["at(robot, bell)", "locked(brakes)"]
    asks: []
