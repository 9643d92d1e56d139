# A try fails (there is no kitchen); "no, ..." replaces the failed step and "try" goes on from it.
domain: bell
script: |
  prepare
  unlock your brakes
  drive to the kitchen
  try
  no, drive to the bell
  try
  yes
expect:
  holds: ["at(robot, bell)"]
  not_holds: ["locked(brakes)"]
after_restart:
  script: |
    @place robot 9 1
    prepare
  expect:
    holds: ["at(robot, bell)"]
    asks: []
