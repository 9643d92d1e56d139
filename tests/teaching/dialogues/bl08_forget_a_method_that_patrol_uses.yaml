# Forgetting signal, which rounds uses, names rounds and asks; "no" keeps it.
domain: bell
script: |
  this is the dock
  signal
  unlock your brakes
  drive to the bell
  ring the bell
  try
  yes
  do the rounds
  signal
  drive to the dock
  try
  yes
  forget how to signal
  no
expect:
  holds: ["rung(bell)", "at(robot, dock)"]
  learned: [signal]
after_restart:
  script: |
    @place bell 5 8
    do the rounds
  expect:
    holds: ["rung(bell)", "at(robot, dock)"]
    asks: []
