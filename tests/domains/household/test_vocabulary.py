"""What people call things, through WordNet and the few aliases it cannot give."""

from __future__ import annotations

from lingua_bt.domains.household import Household
from lingua_bt.world.grounding import noun_matches


def _named(domain: Household, noun: str) -> set[str]:
    kb = domain.kb
    return {t.id for t in kb.things() if noun_matches(noun, t, kb.types)}


def test_wordnet_synonyms_name_the_objects(kitchen: Household, living: Household) -> None:
    assert {"fridge"} <= _named(kitchen, "refrigerator")
    assert "fridge" in _named(kitchen, "freezer")  # a kind of refrigerator
    assert _named(living, "television") == {"tv_1"} == _named(living, "tv")
    assert "loveseat_1" in _named(living, "couch")  # a love seat is a sofa, a couch
    assert "garbagebin_1" in _named(living, "trash can")
    assert "bagofchips_1" in _named(living, "chip")
    assert "kettle" in _named(kitchen, "pot")  # a kettle is a pot


def test_aliases_cover_what_wordnet_cannot(kitchen: Household, living: Household) -> None:
    assert {"mug_1", "glass_1", "longcup_1", "longcup_2"} <= _named(kitchen, "cup")
    assert "xbox_1" in _named(living, "xbox")
    assert "garbagebag_1" in _named(living, "trash bag")


def test_contents_are_things_people_can_name(kitchen: Household) -> None:
    assert _named(kitchen, "water") == {"water"}
    assert "coke_content" in kitchen.kb  # the can is "the coke": the content is not named
    assert _named(kitchen, "coke") == {"coke_1"}
