# The parser's hand-set costs and search limits (lingua_bt.language.config: Costs, Limits).
#
# Every number the parser uses to prefer one reading over another is here, named. Tagging costs
# are added to a reading's cost (lower = likelier; a "bonus" is subtracted); attachment scores and
# reading penalties are compared across readings (higher score = likelier). To change or ablate
# one without editing code, override it at run time:
#
#   lingua parse --set costs.fragment_penalty=0 "put the cup"
#   lingua bench veil --set costs.glue=99 --set limits.max_results=1
#
# A name that is not here, or a value of the wrong type, is rejected by name.

format: 1

costs:
  # ---- tagging: the readings of a word (syntax/tagging.py) ------------------------------------
  unknown_noun: 2.5               # a word the lexicon lacks, read as a noun ("plug in the xbox")
  unknown_verb: 2.5               # ... read as the verb opening a clause, before its object: learnt
  fallback_noun: 3.5              # a known word with no noun reading, read as a noun all the same
  multiword_bonus: 0.3            # per extra word of a closed-class phrase ("next to", "as soon as")
  then_in_place_phrase: 1.0       # "next" as "then" where "next to" is a phrase of place
  genitive_plural: 0.8            # "'s" as a plural ending ("the cd's")
  genitive_is: 1.5                # "'s" as "is" after a noun ("the pot's hot")
  number_noun: 0.5                # a number alone after a preposition is the whole noun phrase ("to 50")
  closed_word_adjective: 1.5      # a particle as an adjective ("the off button", "the tv is off")
  closed_word_open_reading: 1.0   # a control word's ordinary reading ("keep", "start", "left")
  reading_weight_scale: 0.4       # cost per unit of lexicon weight below the word's likeliest reading
  reading_cost_cap: 2.0           # ... at most this much
  adverb_skipped: 0.3             # an adverb the grammar has no place for, kept as the task's
  noun_first_adverb: 1.5          # an adverb reading of a word that is a noun first ("counter")
  compound_noun_bonus: 0.2        # a WordNet compound over several tokens ("living room")
  stranded_preposition: 2.0       # a preposition with no object says where ("the ice cream inside")
  serial_verb: 0.3                # the serial "go" in "go get the cup", skipped
  vocative: 0.5                   # a name before an imperative, skipped ("dave , take the cup")
  reduced_relative: 0.6           # a participle describing a noun ("the bowl filled with chips")
  base_form_participle: 1.5       # ... one spelled as its imperative too ("take the cd put in ...")
  manner_adjective: 0.3           # an adjective after the object says how ("serve it cold")
  dialogue_word_in_sentence: 1.0  # "stop", "try", "done" inside a longer utterance: ordinary words
  dialogue_word_alone: 1.0        # ... alone: dialogue words (a bonus)
  conjunction_mismatch: 0.6       # "and" joining tasks before a noun, or nouns before a verb
  conjunction_final_verb: 1.2     # ... where a clause-final verb follows a PP ("... and microwave")
  list_end_task: 0.8              # "X , Y and Z" read as joining tasks
  list_end_noun_bonus: 0.3        # "X , Y and Z": the last item of a list of nouns
  relative_pronoun: 0.5           # "that", "which", "who" starting a relative clause
  that_pronoun: 0.2               # "that" as a pronoun noun ("take that")
  particle_not_phrasal: 1.0       # a particle after a verb WordNet has no phrasal verb for
  particle_without_verb: 3.0      # a particle with no verb before it
  particle_after_bare_verb: 0.6   # "toggle off the burner": a bonus where the verb is right before
  preposition_of_phrasal: 0.3     # a phrasal verb's particle read as a preposition
  purpose_to: 0.8                 # "to" before a verb starting a purpose ("use the scoop to add ...")
  redundant_to: 0.3               # the goal "to" before a place phrase ("to in front of the tv")
  by_gerund_preposition: 1.0      # "by pouring water": "by" before an -ing verb read as a preposition
  verb_preposition_of: 0.3        # "dispose of the cans": "of" as the verb's preposition
  condition_and: 0.5              # "and" joining two predicates of one condition subject
  delay_bonus: 0.5                # "after ten minutes , ...": a delay before the task
  await_bonus: 0.5                # "wait for the water to boil": an awaited event
  for_without_duration: 3.0       # "for" as a duration with no time unit ahead
  for_duration_preposition: 2.0   # "for" as a preposition with a duration ahead
  clause_verb_cap: 1.0            # a verb starting a clause costs at most this ...
  clause_verb_bonus: 0.2          # ... minus this
  verb_after_noun: 1.5            # a noun reading right after a noun, when a likely verb
  likely_verb_cost: 1.2           # ... "likely": its plain verb reading costs at most this
  likely_verb_margin: 0.7         # a base-form verb within this weight of a word's top reading
  clause_initial_noun: 1.0        # a noun as the first word of the utterance
  noun_beside_adjective: 0.3      # a noun reading no likelier than the word's adjective reading
  verb_after_determiner: 1.5      # a verb right after a determiner
  determiner_adjective: 0.8       # a modifier between a determiner and another modifier, at most
  noun_before_noun: 1.0           # a word with an attested adjective reading as a noun before a noun
  min_adjective_weight: 1.0       # "attested": log(1 + tagged) of at least this (tagged about twice)
  rare_verb_weight: 1.0           # a verb reading this rare gives way to a noun compound (ginger ale)
  lexicalised_senses: 2           # an adjective + noun compound with this many senses is one noun

  # ---- search: the lattice parser (syntax/search.py) ------------------------------------------
  glue: 1.6                       # a missing conjunction assumed before a verb

  # ---- building frames (interpretation/builder.py) --------------------------------------------
  gap: 5.0                        # a verbless clause with no task before it to repeat
  goal_missing: 1.0               # a destination verb with no destination ("put the cup")
  bare_noun_verb: 1.5             # a bare clause of a word that is a noun as much as a verb
  noun_verb_margin: 2.0           # ... "as much": its noun weight within this of its verb weight
  particle_as_destination: 1.0    # "put on burner" after an object was named: read as phrasal
  split_particles: 2.0            # particles before and after the object ("turn back X on")
  object_before_recipient: 1.5    # "give the dog a bone" (two objects, the thing first)
  double_object: 3.0              # two objects side by side, the first no recipient
  placed_list_item: 1.0           # a place list whose last item has a place ("... and the plate in the sink")

  # ---- attachment of prepositional phrases (interpretation/attachment.py) ---------------------
  of_to_noun: 3.0                 # "of" describes the noun before it
  with_content_to_noun: 1.0       # a with-verb's "with" phrase on the object (a penalty)
  source_to_noun: 1.5             # with a destination on the verb, a source describes the object
  place_before_goal: 1.5          # "everything on the floor to the shelf": where it is now
  value_to_noun: 2.0              # a bare number on a noun (a penalty: "the volume to 50")
  far_noun: 0.3                   # a PP on the clause's object rather than the noun just before
  creation_verb_pp: 1.5           # "make eggs on the stove": a thing being made is not yet anywhere
  with_verb: 1.5                  # a with-verb's "with" phrase on the verb ("fill it with water")
  with_other_verb: 0.5            # another verb's "with" phrase on the verb (a penalty)
  complete_object_source: 1.0     # "take the mug from the microwave": a source or goal on the verb
  complete_object_other: 1.5      # ... another PP on the verb (a penalty: "on the table" is the mug's)
  destination: 2.0                # a destination verb's directional PP on the verb
  destination_other: 0.3          # ... another PP on it
  discard_place: 3.0              # "throw away X on the counter": a place on a discarding verb (a penalty)
  takes_pp: 0.5                   # a verb whose WordNet frames take a PP, with to/in/from/toward
  verb_pp_otherwise: 0.5          # any other PP on the verb (a penalty)
  first_pp_without_object: 1.0    # the first PP of a clause without an object, on the verb
  extra_verb_pp: 2.5              # per PP on the verb beyond the first

  # ---- choosing among readings (parser.py) ----------------------------------------------------
  scorer_weight: 10.0             # the world scorer's opinion, weighted to dominate
  fragment_penalty: 3.0           # a reading that is a bare noun phrase, not an instruction
  ellipsis_penalty: 0.5           # per object assumed unsaid
  dropped_word: 2.0               # per word a reading leaves out of its frame (coverage.py)

limits:
  max_results: 4                  # complete parses the search collects before it stops
  base_expansions: 500            # search expansions in all ...
  expansions_per_word: 30         # ... plus this many per word
  stall_expansions: 300           # give up after this many expansions getting no further ...
  stall_per_word: 10              # ... plus this many per word (before the first parse)
  max_scorer_calls: 40            # scorer calls when improving attachments one clause at a time
  max_chain: 3                    # PPs of a clause that may attach anywhere (3**max_chain readings)
  question_words: 12              # longest utterance tried as an inverted question
