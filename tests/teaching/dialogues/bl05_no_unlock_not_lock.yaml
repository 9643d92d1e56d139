# "no, ..." replaces a wrong first step of a bell lesson.
domain: bell
script: |
  chime
  lock your brakes
  no, unlock your brakes
  drive to the bell
  ring the bell
  try
  yes
expect:
  holds: ["rung(bell)", "at(robot, bell)"]
after_restart:
  script: |
    @place bell 1 8
    chime
    how do you chime?
  expect:
    holds: ["rung(bell)"]
    not_said: ["I lock"]
    asks: []
