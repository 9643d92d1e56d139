# Taught with the ring alone: the try plans the way to the bell, and the method needs what ringing
# needs, so after a restart the robot plans again from a new place.
domain: bell
script: |
  summon
  ring the bell
  try
  yes
expect:
  holds: ["rung(bell)"]
after_restart:
  script: |
    @place bell 8 8
    @place robot 1 5
    summon
  expect:
    holds: ["rung(bell)", "at(robot, bell)"]
    asks: []
