"""No word silently dropped: every word of a reading is held by its frame, or the parse is refused.

The sentences are made up for these tests (not corpus sentences); each class of word that used to
fall out of the frame has a few of its own.
"""

from __future__ import annotations

import pytest

from lingua_bt import frames as F
from lingua_bt.language.interpretation.coverage import Coverage, coverage, slots
from lingua_bt.language.parser import Parser, default_parser
from lingua_bt.language.syntax.prepare import prepare
from lingua_bt.language.syntax.tokens import tokenize
from lingua_bt.pipeline import tree_notation


def parser() -> Parser:
    return default_parser()


def account(text: str) -> Coverage:
    cov = parser().account(text)
    assert cov is not None, text
    return cov


def parts(text: str) -> dict[str, str]:
    return {u.word: u.part for u in account(text).uses}


def tree(text: str) -> str | None:
    return tree_notation(parser().parse(text))


@pytest.mark.parametrize(
    "text",
    [
        "please put the red cup on the shelf twice",
        "if the kettle is not full , fill it with water",
        "whenever you see a ball , pick it up",
        "walk to the porch for 5 minutes",
        "keep stirring the soup until it thickens",
        "go get the spoon",
        "put them all in the drawer",
        "how do I tidy the desk ?",
        "what are you doing ?",
        "yes",
    ],
)
def test_every_word_of_an_understood_sentence_is_accounted_for(text: str) -> None:
    cov = account(text)
    assert not cov.dropped, cov.dropped
    assert all(u.part for u in cov.uses)
    covered = {i for u in cov.uses for i in range(u.start, u.end)}
    assert covered == set(range(max(u.end for u in cov.uses)))  # no word left without a use


def test_each_word_names_the_frame_part_that_holds_it() -> None:
    got = parts("please put the red cup on the shelf twice")
    assert got["please"] == "filler"
    assert got["put"] == "verb" and got["cup"] == "noun" and got["red"] == "adjective"
    assert got["on"] == "preposition" and got["shelf"] == "noun"
    assert got["twice"] == "repeat"
    assert parts("go get the spoon")["go"] == "serial verb"
    assert parts("do not open the window")["not"] == "not"


def test_a_frame_that_lacks_a_word_is_caught() -> None:
    """The check reads the frame itself: a frame without one of the phrases misses its words."""
    p = parser()
    tokens = prepare(tokenize("put the cup on the shelf in the cupboard"), p.lexicon, p.closed)
    words = [t.text for t in tokens]
    lattice = p._tagger.tag(tokens)
    best = p._search.search(lattice).parses[0]
    frame = p.parse(" ".join(words)).frame
    assert isinstance(frame, F.Task)
    full = coverage(frame, best.tree, best.skipped, lattice, words, p.lexicon, p.config.words)
    assert not full.dropped
    cut = F.Task(frame.name, frame.verb, frame.particle, frame.args[:1])  # the place is gone
    lacking = coverage(cut, best.tree, best.skipped, lattice, words, p.lexicon, p.config.words)
    assert {u.word for u in lacking.dropped} >= {"shelf", "cupboard"}


def test_slots_list_the_words_a_frame_carries() -> None:
    frame = parser().parse("put two blue mugs next to the sink").frame
    keys = {k for k, _ in slots(frame)}
    assert {"put", "mug", "blue", "2", "next_to", "next", "to", "sink"} <= keys


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a pronoun takes no describing phrase: the phrase is the verb's
        ("heat it in the oven", 'Subtree("heat_in", "it", "oven")'),
        ("rinse them under the tap", 'Subtree("rinse_under", "them", "tap")'),
        ("grab the bowl and cool it in the fridge", None),
    ],
)
def test_a_phrase_after_a_pronoun_belongs_to_the_verb(text: str, expected: str | None) -> None:
    assert not account(text).dropped
    if expected is not None:
        assert tree(text) == expected
    else:
        assert "cool_in" in str(tree(text))


@pytest.mark.parametrize(
    ("text", "label"),
    [("put it on shelf 3", "3"), ("switch to channel nine", "9"), ("wipe table 2", "2")],
)
def test_a_number_naming_a_thing_stays_with_it(text: str, label: str) -> None:
    frame = parser().parse(text).frame
    assert frame is not None
    # the number is the thing's name (``ObjectFrame.label``: the café grounds "table 4" by it)
    found = [o for o in F.walk(frame) if isinstance(o, F.ObjectFrame) and o.label == label]
    assert found, frame
    assert not any(label in o.adjectives for o in F.walk(frame) if isinstance(o, F.ObjectFrame))


@pytest.mark.parametrize(
    ("text", "adverb"),
    [
        ("fill the jug halfway with juice", "halfway"),
        ("place the lamp 2 feet behind the sofa", "2 feet"),
        ("open the fridge and take the butter inside", "inside"),
    ],
)
def test_a_modifier_the_grammar_skips_is_kept_on_its_task(text: str, adverb: str) -> None:
    frame = parser().parse(text).frame
    assert frame is not None
    tasks = [t for t in F.walk(frame) if isinstance(t, F.Task)]
    assert any(adverb in t.adverbs for t in tasks), tasks
    assert not account(text).dropped


@pytest.mark.parametrize(
    "text", ["also , open the door", "so , open the door", "oh , open the door"]
)
def test_a_discourse_word_opening_a_request_is_no_adverb_of_its_task(text: str) -> None:
    """The request's unwrapping takes an opener ("also", "so": ``requests.yaml`` ``openers``)
    and accounts for it: the task has no adverb for it, and nothing else is dropped."""
    frame = parser().parse(text).frame
    assert isinstance(frame, F.Task) and frame.name == "open", frame
    assert not frame.adverbs
    assert not account(text.split(" , ", 1)[1]).dropped


@pytest.mark.parametrize(
    ("text", "prop"),
    [
        ("when the kettle comes to a boil , pour the tea", {"preposition": "coming_to"}),
        ("once the guests come in , greet them", {"adjective": "coming", "particle": "in"}),
        ("make sure the radio is tuned to the news", {"preposition": "tuned_to"}),
        ("make sure the lamp is switched off", {"adjective": "off", "participle": "switched"}),
        ("wait until the jug is 90 percent full", {"adjective": "full", "measure": "90 percent"}),
    ],
)
def test_a_condition_keeps_every_word_of_its_state(text: str, prop: dict[str, str]) -> None:
    frame = parser().parse(text).frame
    assert frame is not None, parser().parse(text).error
    found = [a for a in F.walk(frame) if isinstance(a, F.Assertion)]
    assert found and all(found[0].property.get(k) == v for k, v in prop.items()), found
    assert not account(text).dropped


def test_relative_clauses_and_participles_describe_their_noun() -> None:
    frame = parser().parse("take everything that belongs to me").frame
    assert isinstance(frame, F.Task)
    thing = frame.args[0]
    assert isinstance(thing, F.ObjectFrame)
    assert [r.preposition for r in thing.relations] == ["belonging_to"]
    frame = parser().parse("move the chair facing the window").frame
    assert isinstance(frame, F.Task)
    chair = frame.args[0]
    assert isinstance(chair, F.ObjectFrame) and chair.relations[0].preposition == "face"


def test_a_pronoun_for_several_things_keeps_its_word() -> None:
    frame = parser().parse("put the vase by the lamp and move both to the desk").frame
    assert frame is not None
    assert any(isinstance(a, F.Anaphora) and a.word == "both" for a in F.walk(frame))
    assert not account("put the vase by the lamp and move both to the desk").dropped


def test_the_determiner_phrase_is_kept_whole() -> None:
    frame = parser().parse("bring the other chairs").frame
    assert isinstance(frame, F.Task)
    chairs = frame.args[0]
    assert isinstance(chairs, F.ObjectFrame)
    assert chairs.determiner == "the other" and chairs.cardinality.kind == "all"
    frame = parser().parse("pour the rest of the rice into the pot").frame
    assert isinstance(frame, F.Task)
    rice = frame.args[0]
    assert isinstance(rice, F.ObjectFrame) and (rice.noun, rice.determiner) == ("rice", "rest")


def test_a_reading_that_must_drop_words_is_refused_naming_them() -> None:
    """When no reading holds every word, the parser says which words it could not place
    (here the grammar has no place for the parenthesis, so "in their box" cannot be read)."""
    result = parser().parse("collect the toys and put them in their box (the red one)")
    assert result.frame is None and result.error is not None
    assert result.error.kind == "Unparseable"
    assert "understood the rest" in result.error.message and "their box" in result.error.message
    assert {"in", "box"} <= set(result.error.details["dropped"])
