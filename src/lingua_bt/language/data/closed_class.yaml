# Closed-class words of the language stage, written by hand.
#
# Each section maps a surface form (one or more words) to what the tagger needs. Multi-word entries
# ("next to", "as soon as") are matched longest first. A word may appear in several sections: the tagger
# offers every category it has and the parser's search picks the one the grammar accepts.
#
# Keep this file small and explicit; open-class words (nouns, verbs, adjectives, adverbs) come from the
# WordNet lexicon.

format: 1

# determiner -> [cardinality kind, n]. "the" is exact 1 for a singular noun and all for a plural one.
determiners:
  the: [exact, 1]
  a: [exact, 1]
  an: [exact, 1]
  all: [all, null]
  every: [all, null]
  each: [all, null]
  both: [exact, 2]
  some: [any, null]
  any: [any, null]
  this: [exact, 1]
  that: [exact, 1]
  these: [all, null]
  those: [all, null]
  another: [exact, 1]
  other: [any, null]
  enough: [any, null]
  more: [any, null]
  several: [any, null]
  few: [any, null]
  many: [any, null]
  "no": [exact, 0]

# Words that can stand alone as a noun phrase ("take that", "put everything on the table").
pronoun_nouns:
  everything: all
  anything: any
  something: any
  nothing: "no"  # "nothing is on the table": no thing is
  all: all
  both: both
  some: any
  any: any
  this: this
  that: that
  these: these
  those: those
  one: one
  ones: one
  rest: the
  either: any
  either one: any
  either of them: any
  whichever: any
  whichever one: any
  everything else: all
  no one: none
  noone: none
  none: none
  anything else: any
  something else: any

# Anaphoric pronouns resolved against earlier objects; possessive forms modify a noun.
pronouns: [it, them, they, itself, themselves]
possessives:
  its: anaphora
  their: anaphora
  your: agent
  my: speaker
  our: speaker
you: [you, yourself]
speaker: [me, us, myself, ourselves, i, we]

# Prepositions -> their spelling in method names: only the synonyms docs/notation.md lists are
# normalised (into -> in, onto / on top of -> on, inside (of) -> in, towards -> to).
prepositions:
  in: "in"
  into: in
  inside: in
  inside of: in
  within: "within"
  "on": "on"
  onto: "on"
  upon: "upon"
  "on top of": "on"
  at: "at"
  to: "to"
  towards: to
  toward: to
  from: "from"
  from inside: "from"
  from inside of: "from"
  from within: "from"
  out of: "out_of"
  over to: to
  "off": "off"
  "off of": "off_of"
  with: "with"
  without: "without"
  by: "by"
  near: "near"
  beside: "beside"
  next to: "next_to"
  close to: "close_to"
  closer to: "closer_to"
  in front of: "in_front_of"
  in the middle of: "in_middle_of"
  in the center of: "in_center_of"
  in the centre of: "in_center_of"
  behind: "behind"
  under: "under"
  underneath: "underneath"
  beneath: "beneath"
  below: "below"
  over: "over"
  above: "above"
  across: "across"
  around: "around"
  through: "through"
  along: "along"
  along with: "along_with"
  against: "against"
  between: "between"
  among: "among"
  for: "for"
  of: "of"
  up: "up"
  down: "down"
  out: "out"
  about: "about"
  after: "after"
  before: "before"
  # an exception: the things of the object phrase except these ("everything but the plates");
  # it only ever describes the clause's object (attachment.py), never the verb
  except: "except"
  except for: "except"
  apart from: "except"
  other than: "except"
  but: "except"
  excluding: "except"

# Particles of phrasal verbs ("pick up", "throw out", "turn on", "put away").
particles: [up, down, "on", "off", in, out, away, back, over, around, aside, apart, through, along, outside]

conjunctions:
  and: and
  or: or
  but: and
  plus: and
  as well as: and
  and/or: or

then_words: [then, "after that", afterwards, afterward, next, "and then", later, "after this", finally]

numbers:
  one: 1
  two: 2
  three: 3
  four: 4
  five: 5
  six: 6
  seven: 7
  eight: 8
  nine: 9
  ten: 10
  eleven: 11
  twelve: 12
  thirteen: 13
  fourteen: 14
  fifteen: 15
  sixteen: 16
  seventeen: 17
  eighteen: 18
  nineteen: 19
  twenty: 20
  thirty: 30
  forty: 40
  fifty: 50
  sixty: 60
  ninety: 90
  hundred: 100
  a couple of: 2
  a few: 3
  half: 0.5
  half a: 0.5
  half an: 0.5

frequencies:
  twice: 2
  thrice: 3

# Control words: category names are grammar terminals.
control:
  if: IF
  when: WHEN
  once: WHEN
  as soon as: WHEN
  after: WHEN
  whenever: WHENEVER
  every time: WHENEVER
  each time: WHENEVER
  until: UNTIL
  till: UNTIL
  til: UNTIL
  unless: UNLESS
  while: WHILE
  as long as: WHILE
  else: ELSE
  otherwise: ELSE
  or else: ELSE
  times: TIMES
  time: TIMES
  keep: KEEP
  keep on: KEEP
  begin: BEGIN
  start: BEGIN
  continue: BEGIN
  repeatedly: FOREVER
  continuously: FOREVER
  continually: FOREVER
  forever: FOREVER
  constantly: FOREVER
  again and again: FOREVER
  for: FOR
  not: NOT
  never: NEVER
  # "no need to move it": the instruction not to do something, like "do not"
  no need to: NEVER
  there is no need to: NEVER
  there 's no need to: NEVER
  you do not need to: NEVER
  do not need to: NEVER
  do: DO
  does: DO
  did: DO
  is: BE
  are: BE
  am: BE
  was: BE
  were: BE
  be: BE
  been: BE
  gets: BE
  will be: BE
  should be: BE
  must be: BE
  has to be: BE
  have to be: BE
  needs to be: BE
  need to be: BE
  has been: BE
  is being: BE
  becomes: BE
  has: HAVE
  have: HAVE
  there: THERE
  that: REL
  which: REL
  who: REL
  where: REL
  how: HOW
  what: WHAT
  to: TO
  "'s": GEN
  "?": QMARK
  ",": COMMA
  ".": STOP
  "!": STOP
  ":": COMMA
  forget: FORGET
  make sure: ENSURE
  make sure that: ENSURE
  ensure: ENSURE
  ensure that: ENSURE
  check that: ENSURE
  check if: ENSURE
  # sensing wrappers around a condition: "look to see if / where ...", "check whether ...".
  # The "where" forms predate the fresh held-out freeze and one of them also occurs in a fresh
  # sentence (tests/bench/test_no_heldout_phrases.py tolerates it): kept, since without them
  # such a sentence of the tuning corpus reads as a statement about "look".
  check whether: ENSURE
  check where: ENSURE
  check to see if: ENSURE
  check to see whether: ENSURE
  check to see where: ENSURE
  look to see if: ENSURE
  look to see whether: ENSURE
  look to see where: ENSURE
  look and see if: ENSURE
  look and see whether: ENSURE
  look and see where: ENSURE
  see if: ENSURE
  see whether: ENSURE
  be sure that: ENSURE
  using: USING
  so that: PURPOSE
  so: PURPOSE
  in order that: PURPOSE
  in case: PURPOSE  # "close the curtains in case someone comes": a precaution, said like a purpose
  just in case: PURPOSE

# A semicolon joins two clauses ("take the bowl; throw away the bag"): a task connective like ",",
# never a separator of nouns, and harmless at the end of the utterance (a trailing connective).
clause_separators: [";"]

# Ignored filler words (they leave no trace); "then" and "now" may also separate tasks. ("again" is
# no filler: it is kept as the task's adverb, and the robot does the work again even when it is done.)
fillers: [please, now, just, carefully, kindly, gently, quickly, slowly, simply, too,
          "robot", "okay now", "go ahead and", "can you", "could you", "you could", "you should", "would you", "will you",
          "i want you to", "i would like you to", "you need to", "you must", "try to",
          "make sure to", "be sure to", "learn how to", "learn to", "begin to", "start to", "continue to", "lets", "let's", "first", "firstly", "second", "secondly",
          "lastly", "preferably", "immediately", "as well", "etc",
          "all the way", "right away", "by yourself", "neatly", "evenly", "properly",
          "together", "one at a time", "one by one",
          # verbless conditions that only say the task is optional ("turn it off if needed")
          "if needed", "if necessary", "if possible", "if required", "as needed", "as necessary"]

# Permission: "you can touch the red block now" lifts a rule against it ("do not touch the red
# block"); with no such rule it is a polite instruction, as a filler would be. The task keeps the
# adverb "may" (dialogue.forgetting.PERMISSION), so the tree is the same either way.
permissions: ["you can", "you may", "you are allowed to", "you are free to", "feel free to",
              "it is ok to", "it is okay to", "it is fine to"]

# Corrections of the lesson being taught: replace the last step by the instruction that follows
# ("that's wrong, put it in the bin"; "oops, ..."; "no, ..." says it with the dialogue word "no",
# also before another cue: "no, I meant ..."; "put it in the bin instead"), drop it ("undo that"),
# or drop every step ("start again").
corrections:
  that is wrong: replace
  that was wrong: replace
  that is not right: replace
  that was not right: replace
  that is not what i meant: replace
  actually: replace
  no wait: replace
  oh wait: replace
  wait no: replace
  instead: replace
  i meant: replace
  i mean: replace
  rather: replace
  oops: replace
  whoops: replace
  my mistake: replace
  my bad: replace
  undo that: drop
  undo that step: drop
  undo this step: drop
  undo the step: drop
  undo my last step: drop
  cancel that step: drop
  cancel the last step: drop
  undo it: drop
  undo the last step: drop
  undo the last one: drop
  scratch that: drop
  scratch the last step: drop
  delete that: drop
  delete the last step: drop
  remove that step: drop
  remove the last step: drop
  drop that step: drop
  drop the last step: drop
  forget that step: drop
  forget the last step: drop
  start again: restart
  start over: restart
  begin again: restart
  start from scratch: restart
  start from the beginning: restart
  start all over again: restart

# Repeating the last instruction ("do it again", "once more", "repeat that"; dialogue.session):
# a head with a count ("do that twice more"), a count alone ("again"), or a phrase that needs
# none ("repeat that"). The number is how many more runs.
redo_heads: [do it, do that, do this, do the same, do the same thing, do so, repeat it,
             repeat that, repeat this, repeat the last instruction, repeat the last task]
redo_counts:
  again: 1
  once again: 1
  once more: 1
  one more time: 1
  again once: 1
  twice more: 2
  again twice: 2
  two more times: 2
  three more times: 3
  four more times: 4
redo_alone: [repeat it, repeat that, repeat this, repeat the last instruction,
             repeat the last task, do the same, do the same thing, same again]

# Forgetting what was taught last: "forget that" (the last lesson, place or rule), "forget the last
# lesson" (a method), "forget that rule" (a prohibition). "forget how to ..." names the task.
forget_last:
  forget that: that
  forget this: that
  forget about that: that
  forget what i just taught you: lesson
  forget what i just showed you: lesson
  forget the last lesson: lesson
  forget that lesson: lesson
  forget the lesson: lesson
  forget the last thing i taught you: lesson
  forget that rule: rule
  forget the rule: rule
  forget the last rule: rule
  forget about the rule: rule
  forget about that rule: rule

# Determiners that, after another determiner, describe rather than count: "the other one".
adjective_determiners: [other]

# Time units in seconds.
time_units:
  second: 1
  seconds: 1
  sec: 1
  secs: 1
  s: 1
  minute: 60
  minutes: 60
  min: 60
  mins: 60
  hour: 3600
  hours: 3600
  hr: 3600
  hrs: 3600

# "X of Y": X gives way to what it holds (amount words and containers).
amount_words: [cup, cups, bag, bags, bottle, bottles, can, cans, box, boxes, bowl, bowls, glass, glasses,
               mug, mugs, jar, jars, scoop, scoops, spoonful, spoonfuls, squirt, squirts, piece, pieces,
               slice, slices, pack, packs, packet, packets, carton, cartons, plate, plates, pot, pots,
               bunch, handful, pinch, dash, drop, drops, amount, bit, lot, lots, pair, pairs, couple,
               tablespoon, teaspoon, spoon, kettle, pitcher, serving, servings, portion, portions,
               container, containers, bucket, tub, loaf, stack, pile, sack, case, cup-full,
               ounce, ounces, liter, liters, litre, gallon, quart, pint, quantity, half, third, thirds,
               quarter, kind, sort, type, package, packages]
quantifier_words: [all, some, any, each, both, none, most, one, two, three, four, five, rest, few, many,
                   several, half, either, neither, every]

# Words answering a question, ending a lesson or cancelling.
dialogue:
  "yes": affirmative
  yeah: affirmative
  yep: affirmative
  yup: affirmative
  sure: affirmative
  ok: affirmative
  okay: affirmative
  right: affirmative
  correct: affirmative
  exactly: affirmative
  "no": negative
  nope: negative
  nah: negative
  wrong: negative
  try: terminal
  try it: terminal
  done: terminal
  that is it: terminal
  that is all: terminal
  that is everything: terminal
  i am done: terminal
  finished: terminal
  never mind: cancel
  nevermind: cancel
  forget it: cancel
  that is enough: cancel
  enough: cancel

# Cancelling: a cancel verb alone ("stop") or with what the robot is doing as its object ("quit
# whatever you are doing", "cancel all of it"); each pair is a dialogue word "cancel". A cancel
# verb with any other object is a task ("stop the blender").
cancel_verbs: [stop, quit, cancel, abort, halt, cease]
current_activity: [everything, it, that, this, all, "all of it", "all of that", "all that", "all this",
                   "what you are doing", "whatever you are doing", "everything you are doing",
                   "doing that", "doing it", "doing this", "doing everything", "the task", "your task",
                   "the job", "your job", "the lot", "all of this", "all the tasks", "all your tasks",
                   "all tasks", "what you are up to", "everything you do"]

# Verbs of motion that take a destination but no object ("walk to the fridge").
motion_verbs: [go, walk, come, run, drive, head, return, travel, proceed, step, navigate, sit, stand, wait,
               look, stay, move]
# Verbs whose prepositional phrase is their destination, source or content by default.
pp_verbs: [put, place, pour, move, bring, take, set, add, transfer, drop, dump, throw, carry, insert, lay,
           fill, empty, serve, give, hand, load, push, pull, slide, stack, arrange, toss, position, return,
           scoop, sprinkle, spread, squeeze, drizzle, rinse, wash, mix, stir, heat, cook, boil, microwave,
           hang, plug, connect, attach, remove, get, turn, switch, wipe, clean, cover, top, walk, go, come,
           replace, keep, leave, store, organize, organise, gather, collect, fetch, grab, pick, discard,
           dispose, open, close, change, hook, line, seat, shift, relocate, drag, rotate, face, look]
# Bounds before a duration ("for no more than 3 minutes"): the duration is kept, the bound dropped.
duration_bounds: ["no more than", "not more than", "no longer than", "at most", "at least", "up to",
                  "less than", "more than", "about", "around", "roughly", "approximately"]
# A distance before a preposition or comparative ("4 feet in front of", "two inches closer to")
# only refines the place; the notation keeps the place and drops the distance.
length_units: [foot, feet, inch, inches, meter, meters, metre, metres, centimeter, centimeters, cm,
               yard, yards, step, steps]
# Verbs that act on an apparatus or container, not on what was put in it: after "put the disc in the
# tray", "close it" closes the tray; "connect it", "turn it on" after "in the xbox"/"on the stove" too.
apparatus_verbs: [close, shut, open, connect, plug, unplug, lock, unlock, seal, start, switch, turn,
                  power, activate, run, preheat]
# These verbs need a destination: "put the cup" alone leaves out where (the parse that finds one,
# "put the cup and plate in the sink", is preferred over "put the cup" + "plate in the sink").
goal_verbs: [put, place, lay, position]
# After these verbs the object is complete: a following "on the table"/"from the fridge" describes it.
complete_object_verbs: [pick, grab, get, take, fetch, find, grasp, hold, lift, collect, gather, remove,
                        open, close, clean, wash, use, see, choose, select, turn, switch, toggle, start,
                        play, watch, eat, drink, cook, boil, heat, prepare, make]
# Verbs of creation: their object does not exist yet, so it cannot already be somewhere; a place,
# instrument or beneficiary after it belongs to the verb ("make eggs on the stove", "make a playlist
# with rock songs", "prepare food for me").
creation_verbs: [make, prepare, brew, bake, build, create, assemble]
# Light verbs: most of what they mean is in their object ("do the rounds", "take a break", "have a
# rest"). With an object that names no kind of thing, the verb and the object together name a task.
light_verbs: [do, take, have, make, give, get]
# The prepositions that usually begin a destination/source for those verbs despite the default above.
directional_prepositions: [to, in, into, "on", onto, next_to, close_to, closer_to, in_front_of, from, out_of, "off", under,
                           underneath, beneath, off_of, behind, near, beside, by, over, for, inside, toward, towards, against,
                           on_top_of, above, across, around, through, between, among, at, along]
# Verbs whose "with" phrase is an argument (content, instrument or partner): fill_with, connect_with.
with_verbs: [fill, mix, stir, cover, top, serve, wash, clean, wipe, scoop, replace, rinse, scrub, feed,
             garnish, sprinkle, open, cut, hit, tie, wrap, combine, pair, load, stuff, decorate,
             connect, hook, link, sync, match, set]
# Sensing verbs: a clause with one of these can be a condition ("you see a block"), "do you ... ?"
# with one is a yes/no question ("do you hear a bell?"), a bare one keeps no object ("look and see"),
# and the trees test one against the world (trees/conditions.py). The one list for all of them.
# Of the ENSURE phrases, those that ask for a state to be made so ("check if" only tests it).
goal_ensures: [make sure, make sure that, ensure, ensure that, be sure, be sure that]
sensing_verbs: [see, find, detect, notice, hear, spot, feel, smell, observe, sense, perceive]
# Arrivals: "when you reach the office", "once you get back to the kitchen", "until you arrive at
# the hallway" are the robot coming to be at the place, a condition (as "you are at the office"),
# never a step. Each verb with the prepositions before its place ([]: the place is its object).
arrival_verbs:
  reach: []
  arrive: [at, in]
  get: [to]
  come: [to]
  return: [to]
# A prefix written apart from its adjective ("non-red" is read "non red") that negates it: "the
# non-red block" is a block that is not red.
negative_prefixes: [non]

# ---- word lists of the tagger, the builder and the question reader ------------------------------
# Words after which a clause may start (a fused phrasal verb is split only there).
break_words: [",", and, then, or, ";", "."]
# "'s" after these is "is", not a genitive.
be_after: [it, that, there, what, here, where, who, he, she, this, which]
# Closed-class words that are also ordinary words and keep their lexicon readings.
also_open: [keep, begin, start, continue, time, once, after, forget, there, done, finished, try,
            right, correct, sure, ok, okay, back, away, aside, together, apart, one, left,
            while, wrong, set, can, have, has, does, do, using, rest, more, other, few, half, first,
            second, next, last, lastly, instead, rather, actually]
# Particles and prepositions that can also be adjectives ("the off button", "the tv is off").
adjective_particles: ["on", "off", out, down, up, inside, outside, over]
# Prepositions that also stand alone as adverbs of place ("grab the sorbet inside").
locative_adverbs: [inside, outside, underneath, beneath, below, above, behind, near]
# "go get the cup": a serial verb before another verb, with no destination, is no task of its own.
serial_verbs: [go, come]
# Free relatives name a person by what they do: "give it to whoever wants it" (a person who ...).
free_relatives: [whoever, whomever, whosoever]
# An utterance starting with one of these (or ending in "?") that does not parse is a question.
question_words: [what, where, which, who, why, how, can, could, is, are, do, does, will, would,
                 should, did, whose, when]
# Subject-auxiliary inversion: "is the block red?", "do you see a block?", "can you take it?".
copulas: [is, are]
# Perfect auxiliaries: inverted in a question about a state a change left ("has the bell rung?"),
# and a past participle right after one is a perfect ("once the oven has warmed up").
perfect_auxiliaries: [has, have, had]
do_auxiliaries: [do, does]
modals: [can, could, would, will]
# A bare "some"/"any" leaves its noun unsaid and refers like a pronoun of either number.
partitives: [some, any, none]
# Sources: with a destination on the verb, a source describes the object ("from the shelf").
source_prepositions: [from, out_of, off_of]
# A complete-object verb ("take", "get") takes these on the verb; other PPs describe the object.
source_or_goal_prepositions: [to, from, out_of, "off", off_of, for]
# A verb's PP objects that are not places things were put in ("close it" never means these).
not_place_prepositions: [from, out_of, "off", off_of, with, for]
# "wait (a minute) for the water to boil": the surface forms before an awaited event.
await_verbs: [wait, waits]
# Articles: after another determiner ("all the cups") they add nothing to it (the frame keeps one).
articles: [the, a, an]
# Quantifiers that float after a pronoun and leave it unchanged ("put them all on the desk").
floating_quantifiers: [all, both, each]
# Auxiliaries are never nouns ("has" is not the plural of "ha", "does" not of "doe").
auxiliaries: [has, have, had, does, do, did, is, are, was, were, am, be, been, being]
# Negative quantifiers: a condition about "no cup", "nothing", "nobody" is a negated one about any
# such thing. Each maps to the noun it stands for ("" for a determiner or a pronoun).
negative_quantifiers:
  "no": ""
  none: ""
  nothing: thing
  nobody: person
  no one: person
  noone: person
# "throw me the ball" is "throw the ball to me": verbs whose recipient is a "to" argument although
# WordNet lists no "Somebody ----s something to somebody" frame for them (others take "for").
recipient_to_verbs: [throw, toss, serve, feed, pass, hand, mail, email, return]
# Verbs (with their particle) that get rid of a thing: their particle says where it goes, so a
# place after the object other than a container ("in", "into the bin") says where the thing is
# now ("throw away the cans on the counter").
discard_verbs: [throw away, throw out, toss away, toss out, chuck away, chuck out, clear away,
                clear off, throw off]
# Prepositions said as the goal of a motion, not only a place: a place said before one of these
# is where the thing is now ("drop each sock on the bed into the basket").
goal_prepositions: [to, into, onto, towards, toward, over to, in to, on to]
# Properties the robot can see or feel (colours, temperatures, sizes, states): before a noun they
# describe it, even where WordNet lists the pair ("hot water", "green tea"); another adjective
# with its noun in WordNet names a kind of thing of its own ("remote control", "soft drink").
property_adjectives: [red, green, blue, yellow, black, white, brown, orange, purple, pink, grey, gray,
                      hot, cold, warm, cool, big, small, large, little, tall, short, long, clean, dirty,
                      empty, full, wet, dry, fresh, old, new, open, closed, sweet, sour, heavy, light]
# States of containers: "until it is full" means the container things go into or the one being
# filled ("tip the beans into the jar until it is full": the jar), not what is poured.
container_states: [full, empty, overflowing, half full, filled]
filling_verbs: [fill, refill, top, empty]
