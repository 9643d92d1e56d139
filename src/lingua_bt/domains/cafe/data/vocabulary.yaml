# How customers ask the café robot for things: the words for its methods, states and places.
#
# A request's task is matched to the first method listed for its verb (with its particle: "turn
# on", "pick up"; longest first) whose parameters its words fit: "bring X to table 2" is deliver
# (an item and a place), "bring me X" pick_up (an item), "bring me X" after "I'm at table 3"
# deliver again. The goal is then the method's effects (see goals/derive.py). A robot blocks or
# crowds a place by standing at it: "try not to block the exit" is ~RobotNear_Exit.

format: 1

methods:
  deliver: [bring, take, carry, deliver, serve, put, place, set, leave, drop, drop off, move, get,
            fetch, grab, provide, send, give, hand, pass, offer, put down, set down, transfer,
            bring over, take over, bring back, take back, return, have, run, pop, stick, lay]
  pick_up: [pick up, pick, get, fetch, grab, bring, take, give, hand, pass, collect, hold, provide,
            offer, carry, find, bring over, serve, have, lift, take out, get out, pass over]
  drive_to: [go, come, head, move, drive, walk, travel, proceed, return, wait, stay, meet, hang,
             hang around, hang out, approach, visit, go back, come back, come over, go over,
             head over, move over, get, remain, linger, loiter, stand, park, roll, go near,
             come near, pop over, swing by, block, obstruct, crowd, clutter]
  make: [make, prepare, brew, cook, bake, fix, whip up, produce, get ready, heat, boil, pour]
  clean: [clean, clean up, wipe, wipe down, sweep, sweep up, mop, mop up, tidy, tidy up, arrange,
          rearrange, straighten, straighten up, clear, clear up, vacuum, hoover, dust, scrub,
          organise, organize, sort out, fix up, polish, wash, neaten, neaten up, put right,
          set right, sanitise, sanitize, disinfect]
  turn_on: [turn on, switch on, put on, start, run, activate, power on, light, start up, flip on]
  turn_off: [turn off, switch off, stop, deactivate, power off, shut off, shut down, put out, kill,
             flip off, turn out]
  turn_down: [turn down, lower, reduce, decrease, drop, cool, cool down, bring down, dial down,
              crank down, nudge down]
  turn_up: [turn up, raise, increase, warm, warm up, boost, bring up, dial up, heat up, crank up,
            push up, nudge up]
  close: [close, shut, draw, pull, lower, close up, pull down, pull across, draw across]
  open: [open, draw back, pull back, open up, raise, pull up, pull open]

# Verbs asking for the opposite of a method's goal: "avoid the bar", "stay away from the exit",
# "take the chips away from table 1".
opposites:
  drive_to: [avoid, stay away, keep away, keep clear, steer clear, keep off, stay clear,
             stay out, keep out, leave]
  deliver: [move away, take away, clear away, get away, remove, clear off, take off, move off,
            clear from, lift off, clean off, wipe off, move from, carry off, carry away]

# Verbs that, said with no place, ask for nothing to change: "head to the entrance and wait
# there" (the robot is there already when it waits).
idle: [wait, stay, remain, stand, linger, hang on, hold on, stand by]

# The states an adjective (or particle, or participle) says a thing is in, per predicate: the
# words that say it holds (is) and those that say it does not (not). "The curtain is closed", "make sure the
# AC is on", "I'd like the floor clean".
states:
  Closed:
    is: [closed, shut, drawn, down, pulled, lowered]
    not: [open, opened, undrawn, up, raised]
  Active:
    is: ["on", running, active, working, going, operating, lit, started, switched, turned]
    not: ["off", stopped, inactive, dead]
  IsClean:
    is: [clean, cleaned, tidy, tidied, neat, spotless, wiped, swept, mopped, arranged,
           rearranged, straight, straightened, organised, organized, orderly, sorted, dry]
    not: [dirty, messy, untidy, filthy, sticky, wet, disorganised, disorganized]
  Exists:
    is: [ready, made, prepared, available, brewed, done, there, served, on hand, in stock,
           fresh, hot]
    not: []
  Low:
    is: [low, lowered, down, cool, cooler, cold, colder, reduced, turned down]
    not: [high, raised, up, warm, warmer, hot, higher, increased]

# Prepositions of "X is on P": an item on a place is On_X_P; the robot at a place RobotNear_P.
placements: ["on", onto, at, in, into, to, by, near, beside, next_to, inside, over, upon,
             on_top_of, close_to, next, around]

# Only one at a time: an item is on one place or held (a later On or Holding of it replaces an
# earlier one), the robot is near one place (a later RobotNear replaces an earlier one).
one_at_a_time:
  - {predicates: ["On", Holding], same: first}
  - {predicates: [RobotNear], same: none}

# States a customer may mention without asking for anything, and what the robot then offers to
# do, in words it understands itself (a "yes" makes it the request). {it} is the thing mentioned
# when it is one the offer can apply to, else the default.
offers:
  - {when: [gloomy, dark, dim, dull, murky, shadowy, dingy], offer: "turn on a light"}
  - {when: [bright, sunny, glaring, dazzling, blinding, glare], offer: "close the curtain"}
  - {when: [hot, warm, stuffy, boiling, sweltering, humid, muggy, baking, roasting],
     offer: "turn the temperature down"}
  - {when: [cold, chilly, freezing, cool, nippy, icy, frosty], offer: "turn the temperature up"}
  - {when: [dirty, messy, untidy, filthy, sticky, mess, grubby, dusty],
     offer: "clean {it}", default: "the floor", applies_to: furniture}
