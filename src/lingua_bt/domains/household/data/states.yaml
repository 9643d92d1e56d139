# How the VEIL-500 data's state names are read (lingua_bt.domains.household.states).
#
# The environments, Objects.xml and domainKnowledge.pddl spell some states differently; every
# spelling is mapped onto the PDDL's name (the rules test those), then shown to the robot's
# knowledge base as a relation people can talk about.
format: 1

# Other spellings of a PDDL state name.
aliases:
  Chocalate: Chocolate      # Objects.xml's header
  HasChips: Chips           # environments and Objects.xml (the PDDL has no name for chips)
  HasGarbage: Garbage       # environments
  WaterIsOpen: TapIsOn      # Objects.xml's header

# States that say what an object holds: (state X Water) is contains(x, water). Pouring moves all
# of them (the PDDL's pour lists the first eleven only).
contents: [Water, Coffee, Coke, EnergyDrink, IceCream, Chocolate, CanadaDry, Vanilla, Salt,
           Ramen, Egg, Chips, Garbage]

# A drink's "Filled" means it holds that drink (Coke_1 Filled=True is a full can of coke);
# elsewhere Filled is the flag "full".
filled: Filled

# The other states: a one-place relation of the object (or of one of its parts, named by what
# follows the owner's name: the Stove's StoveFire1 is its part StoveFire_1).
flags:
  temperatureHigh: {relation: hot}
  IsOn: {relation: "on"}
  MicrowaveIsOn: {relation: "on"}
  TapIsOn: {relation: "on"}
  DoorIsOpen: {relation: open}
  IsOpen: {relation: open}
  LeftDoorIsOpen: {relation: open, part: LeftDoor}
  RightDoorIsOpen: {relation: open, part: RightDoor}
  WaterDispenserIsOpen: {relation: "on", part: Button}
  StoveFire1: {relation: "on", part: Fire_1}
  StoveFire2: {relation: "on", part: Fire_2}
  StoveFire3: {relation: "on", part: Fire_3}
  StoveFire4: {relation: "on", part: Fire_4}
  ScoopsLeft: {relation: scoops_left}
  CD: {relation: has_cd}
  Spoon: {relation: has_spoon}
  Fork: {relation: has_fork}
  Channel1: {relation: channel_1}
  Channel2: {relation: channel_2}
  Channel3: {relation: channel_3}
  Channel4: {relation: channel_4}
  Channel5: {relation: channel_5}
  Channel6: {relation: channel_6}
  Volume: {relation: loud}
  Filled: {relation: full}

# Values that mean "false" (everything else, such as 1, 2, 12 or True, means "true"); Volume
# is loud only at or above loud_volume (the environments give 20, 100 or Low).
false_values: ["false", "0", "", "none", "null", "low"]
loud_volume: 50
# Data-only states with no meaning for the rules.
ignored: [Color, PercentFilled]
