# A method without arguments from three primitives; after a restart the bell stands elsewhere.
domain: bell
script: |
  signal
  unlock your brakes
  drive to the bell
  ring the bell
  try
  yes
expect:
  holds: ["rung(bell)", "at(robot, bell)"]
  learned: [signal]
after_restart:
  script: |
    @place bell 2 8
    @place robot 8 2
    signal
  expect:
    holds: ["rung(bell)", "at(robot, bell)"]
    asks: []
