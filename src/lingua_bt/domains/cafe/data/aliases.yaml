# What people call the café's objects where neither the spec's own name nor WordNet says it.
#
# The café names each object by splitting the spec's name into words ("WindowTable5" is a "window
# table" numbered 5, "SugarlessGum" "sugarless gum") and matches what people say through WordNet
# (a word sharing a sense with the name, "yoghurt" for "yogurt", "crisps" for "chips", or a kind of
# it, "latte" for "coffee"). This file is only for the rest: the spec's spellings and typos, names
# written as one word, brands and abbreviations, and the everyday names of places. Each entry maps
# a spec name to extra names, written as people say them (lower case, singular).

format: 1
aliases:
  # the spec writes these as one word or misspells them
  Softdrink: [soft drink]
  CocountMilk: [coconut milk]
  MedicalAdhensiveTape: [medical adhesive tape, medical tape, adhesive tape, tape, sticking plaster, plaster]
  # abbreviations and brands
  ADMilk: [ad calcium milk, ad milk, almond milk]
  NFCJuice: [juice, orange juice, fruit juice, not from concentrate juice]
  PaperCupStarbucks: [starbucks cup, starbucks paper cup]
  Bernachon: [bernachon chocolate]
  CubeSugar: [sugar cube, sugar]
  SugarlessGum: [sugar free gum, sugar-free gum, gum]
  SpringWater: [mineral water, bottled water]
  # the spec's only paper for the table: napkins and serviettes are what a customer asks it by
  Tissue: [napkin, paper napkin, serviette, table napkin]
  AC: [air conditioning, air conditioner, aircon, air con, air conditioning unit]
  ACTemperature: [temperature, air conditioning temperature, air conditioner temperature, thermostat]
  TubeLight: [fluorescent light, strip light]
  HallLight: [hallway light, ceiling light]
  Curtain: [blind, drape, shade]
  Chairs: [seat]
  # places, as they are called at the counter
  Bar: [bar counter, counter, main bar, front counter]
  Bar2: [second counter, second bar counter]
  CoffeeStation: [coffee area, coffee counter, coffee corner, coffee bar, coffee machine area]
  WaterStation: [water area, water counter, water point]
  MerchZone: [merchandise zone, merchandise area, merch area, shop]
  VIPLounge: [vip area, vip room]
  LoungeArea: [lounge, seating area]
  ReadingNook: [reading corner, reading area, nook]
  HighSeats: [high seat area, high stool, stool]
  Entrance: [front door, way in]
  Exit: [way out]
