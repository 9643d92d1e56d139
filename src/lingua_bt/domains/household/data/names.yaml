# What people call the classes of the household objects (lingua_bt.domains.household.vocabulary).
#
# The words come from WordNet 3.0 through tools/gen_household_names.py, which writes
# wordnet_names.tsv: for each class, the synonyms of its sense, its hypernyms (up to
# hypernym_depth levels) and, for a class named by its own noun, its direct hyponyms ("freezer" is a
# kind of refrigerator, so it names the fridge).
#
#   wordnet:  the WordNet noun to use when the class's own name is none ("garbage bin") or a brand;
#   lexfile:  which sense to take, by WordNet lexicographer file (default: artifact, then food,
#             then substance): coke the drink, not the fuel;
#   sense:    the sense number, where even that picks the wrong one (plate 4: the dish, not home
#             plate);
#   aliases:  only what WordNet cannot give: names of brands and consoles, the corpus's one-word
#             spellings of compounds ("icecream", "longcup", "gamecd"), a few everyday names WordNet
#             files under another sense or not at all (a mug or a glass is "a cup"; the tap is the
#             sink knob; "the heat" is a burner; syrup and beer come in "bottles", cans of drink
#             are "soda"; forks and spoons are "silverware"), and the parts named after their
#             owner.
format: 1
hypernym_depth: 3
too_general: [artifact, artefact, object, physical object, whole, unit, instrumentality,
              instrumentation, device, entity, physical entity, abstraction, matter, substance,
              material, stuff, part, portion, component, constituent, element, thing, equipment,
              commodity, trade good, good, consumer goods, merchandise, ware, product, production,
              creation, system, structure, construction, implement, covering, projection, support,
              apparatus, setup, regulator, receiver, receiving system, set, dope, home, base, bag,
              compound, chemical compound, binary compound, nutrient, solid, liquid, fluid,
              foodstuff, food product, drinkable, potable, alimentary paste, receptacle,
              source of illumination, optical disk, optical disc, memory device, storage device,
              recording, sweetening, sweetener, nourishment, nutrition, sustenance, aliment,
              alimentation, victuals, angiosperm, flowering plant, spermatophyte, phanerogam,
              seed plant, vascular plant, tracheophyte, fixture, plumbing fixture, padding,
              cushioning, electrical device, electronic equipment, mechanical device, mechanism,
              sheet, flat solid, durables, durable goods, consumer durables, control, controller,
              switch, electric switch, electrical switch, boss, dish, drug of abuse, street drug,
              course, afters]
classes:
  counter: {}
  stove: {aliases: [cooker, stovetop, stove top]}
  stove_fire: {wordnet: burner, aliases: [stove burner, front burner, back burner, heat, fire]}
  stove_knob: {wordnet: knob, aliases: [stove knob, burner knob]}
  sink: {}
  sink_knob: {wordnet: faucet, aliases: [tap, water tap, sink knob]}
  fridge: {}
  fridge_left_door: {wordnet: door, aliases: [fridge door, refrigerator door, left door,
                                               left fridge door]}
  fridge_right_door: {wordnet: door, aliases: [freezer door, right door, right fridge door]}
  fridge_button: {wordnet: push button, aliases: [water dispenser, dispenser]}
  microwave: {}
  microwave_door: {wordnet: door, aliases: [microwave door]}
  microwave_button: {wordnet: push button, aliases: [microwave button]}
  kettle: {aliases: [coffee pot]}
  mug: {aliases: [cup]}
  long_cup: {wordnet: cup, aliases: [longcup]}
  glass: {aliases: [cup]}
  plate: {sense: 4, aliases: [dish]}
  bowl: {aliases: [dish]}
  spoon: {aliases: [silverware]}
  fork: {aliases: [silverware]}
  ice_cream: {lexfile: food}
  ice_cream_scoop: {wordnet: scoop, sense: 6}
  ramen: {wordnet: noodle, aliases: [ramen]}
  instant_ramen: {wordnet: noodle, aliases: [ramen, instantramen]}
  syrup: {lexfile: food, aliases: [bottle, syrup bottle, chocolate syrup, vanilla syrup]}
  boiled_egg: {lexfile: food, aliases: [egg]}
  salt: {lexfile: food}
  coke: {lexfile: food, aliases: [can, coke can, soda]}
  energy_drink: {wordnet: soft drink, aliases: [energy drink, can, soda]}
  canada_dry: {wordnet: ginger ale, aliases: [canada dry, canada, can, soda]}
  beer: {lexfile: food, aliases: [bottle, beer bottle]}
  loveseat: {}
  armchair: {}
  coffee_table: {aliases: [center table, centre table]}
  tv_table: {wordnet: table, aliases: [tv stand, tv table]}
  snack_table: {wordnet: table, aliases: [snack table]}
  study_table: {wordnet: desk, aliases: [study table]}
  shelf: {}
  book: {lexfile: artifact}
  pillow: {}
  tv: {}
  tv_remote: {wordnet: remote control, aliases: [tv remote, television remote]}
  tv_power_button: {wordnet: push button, aliases: [power button]}
  tv_remote_power_button: {wordnet: push button, aliases: [power button]}
  xbox: {aliases: [xbox, console, game console]}
  xbox_controller: {aliases: [controller, xbox controller, game controller, xboxcontroller]}
  cd: {aliases: [game, movie, dvd, disc, disk, gamecd, game cd]}
  bag_of_chips: {wordnet: potato chip, aliases: [bag of chips, chip bag]}
  garbage_bag: {wordnet: bag, aliases: [garbage bag, trash bag, trash]}
  garbage_bin: {wordnet: ashcan, aliases: [garbage bin]}
  lamp: {}
  light: {lexfile: artifact}
  flower: {}
# The contents the states name (states.yaml), as nouns.
contents:
  water: {lexfile: substance}
  coffee: {lexfile: food}
  chocolate: {lexfile: food}
  vanilla: {lexfile: food}
  ice_cream: {lexfile: food}
  egg: {lexfile: food}
  salt: {lexfile: food}
  ramen: {wordnet: noodle}
  coke: {lexfile: food}
  energy_drink: {wordnet: soft drink}
  canada_dry: {wordnet: ginger ale}
  chips: {wordnet: potato chip}
  garbage: {sense: 1}
