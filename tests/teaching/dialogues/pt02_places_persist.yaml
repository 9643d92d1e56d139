# Named places are answered and persist beside the methods: after a restart the lounge is known.
domain: patrol
script: |
  @place robot 2 2
  this is the kitchen
  @place robot 2 5
  this is the lounge
  visit the kitchen
  drive to the kitchen
  try
  yes
expect:
  holds: ["at(robot, kitchen)"]
  said: ["OK, this is the kitchen.", "OK, this is the lounge."]
after_restart:
  script: |
    @place robot 7 7
    visit the lounge
  expect:
    holds: ["at(robot, lounge)"]
    position: {robot: [2, 5]}
    asks: []
