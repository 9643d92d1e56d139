# Goal conditions of the ten VEIL-500 objectives (lingua bench household; bench/household_goals.py).
#
# Each objective is reached when one of its `any` alternatives holds at the end of an interaction.
# An alternative binds variables to the things a noun names (as the robot grounds nouns: "table"
# names every kind of table, "a|b" either noun): `some` variables need one such thing (together),
# `every` variables all of them (and at least one), and all the atoms of `all` must hold. An atom is
# [relation, term...] over the robot's knowledge base (the relations of
# domains/household/relations.py, and on_or_in); a term is a variable, a content by its PDDL state
# name (Water, Coffee, Ramen...), or a noun (some thing it names). [not, atom] negates. The conditions say what a person would check, written from the objectives' names and
# the corpus authors' descriptions before any interaction was run; the benchmark reports them
# against the 51 human demonstrations too (`household_replay.csv`).
format: 1
objectives:
  1:
    name: making ramen
    any:
      - some: {x: portable}          # ramen cooked in hot water
        all: [[filled_with, x, Ramen], [filled_with, x, Water], [hot, x]]
      - some: {x: instant ramen}     # instant ramen with hot water
        all: [[filled_with, x, Water], [hot, x]]
  2:
    name: making affogato
    any:
      - some: {x: portable}          # ice cream with coffee poured on it
        all: [[filled_with, x, Coffee], [filled_with, x, IceCream]]
  3:
    name: boiling water
    any:
      - some: {x: portable}
        all: [[filled_with, x, Water], [hot, x]]
  4:
    name: clean the kitchen
    any:
      - every: {x: plate, y: mug}    # the dishes are in the sink
        all: [[on_or_in, x, sink], [on_or_in, y, sink]]
  5:
    name: make breakfast
    any:
      - some: {p: plate}             # the egg served on a plate
        all: [[filled_with, p, Egg]]
      - some: {p: plate, e: boiled egg}
        all: [[on_or_in, e, p]]
  6:
    name: game night
    any:
      - some: {x: xbox, t: tv}       # a game in the console, the tv on
        all: [[has_cd, x], ["on", t]]
  7:
    name: clean the room
    any:
      - every: {x: beer, y: coke}    # the drinks thrown away
        all: [[on_or_in, x, garbage bin|garbage bag], [on_or_in, y, garbage bin|garbage bag]]
  8:
    name: movie night
    any:
      - some: {x: xbox, t: tv, c: bag of chips, s: table}
        all: [[has_cd, x], ["on", t], [on_or_in, c, s]]
  9:
    name: prepare the room for study night
    any:
      - some: {t: tv, b: book, s: table}
        all: [[not, ["on", t]], [on_or_in, b, s]]
  10:
    name: party
    any:
      - some: {d: beer, c: bag of chips, s: table, u: table}
        all: [[on_or_in, d, s], [on_or_in, c, u]]
