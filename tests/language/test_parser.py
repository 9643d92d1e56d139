"""Construct tests for the language stage: one test (or parametrised case) per construct.

Each test parses an utterance and asserts the frame's fields; golden JSON for representative
utterances is in test_golden.py.
"""

from __future__ import annotations

import pytest

from lingua_bt import frames as F
from lingua_bt.language.parser import ParseContext, Parser, ParseResult, parse


def frame(text: str, context: ParseContext | None = None) -> F.Frame:
    res = parse(text, context)
    assert res.ok, (text, res.error and res.error.to_dict(), res.error and res.error.details)
    assert res.frame is not None
    return res.frame


def task(text: str) -> F.Task:
    f = frame(text)
    assert isinstance(f, F.Task), f
    return f


def nouns(t: F.Task) -> list[str]:
    out = []
    for a in t.args:
        if isinstance(a, F.Anaphora):
            a = a.resolved if a.resolved is not None else a
        out.append(getattr(a, "noun", None) or a.type)
    return out


# ---- imperatives ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text,name,args",
    [
        ("pick up the block", "pick_up", ["block"]),
        ("pick the block up", "pick_up", ["block"]),
        ("turn the tv on", "turn_on", ["tv"]),
        ("turn on the tv", "turn_on", ["tv"]),
        ("put the block away", "put_away", ["block"]),
        ("take out the milk", "take_out", ["milk"]),
        ("walk to the fridge", "walk_to", ["fridge"]),
        ("put the ball on the table", "put_on", ["ball", "table"]),
        ("put the block in the bin", "put_in", ["block", "bin"]),
        ("pour it into the mug", "pour_in", ["anaphora", "mug"]),
        ("fill the pot with water", "fill_with", ["pot", "water"]),
        ("put the book next to the lamp", "put_next_to", ["book", "lamp"]),
        ("move couch in front of television", "move_in_front_of", ["couch", "television"]),
        ("put the cup on top of the box", "put_on", ["cup", "box"]),
        # one order whatever the surface: the thing, then the recipient marked by "to"
        ("give me the cup", "give_to", ["cup", "speaker"]),
        ("bring us the coke", "bring_to", ["coke", "speaker"]),
        ("open the fridge", "open", ["fridge"]),
        ("put the game controller and remote on the desk", "put_on", ["set", "desk"]),
    ],
)
def test_imperatives(text: str, name: str, args: list[str]) -> None:
    t = task(text)
    assert t.name == name
    assert nouns(t) == args


def test_verb_and_particle_fields() -> None:
    t = task("pick the block up")
    assert (t.verb, t.particle, t.negated) == ("pick", "up", False)
    assert t.text == "pick the block up"


def test_pp_attachment_modifier_after_complete_object_verb() -> None:
    t = task("pick up the ball on the table")
    assert t.name == "pick_up"
    (ball,) = t.args
    assert isinstance(ball, F.ObjectFrame)
    assert ball.relations[0].preposition == "on"
    assert getattr(ball.relations[0].object, "noun", None) == "table"


def test_source_of_a_complete_object_verb_is_an_argument() -> None:
    # the gold set writes "take the mug from the microwave" as take_from(mug, microwave)
    t = task("take the mug from the microwave")
    assert t.name == "take_from" and nouns(t) == ["mug", "microwave"]
    t = task("get the mug in the sink")
    assert t.name == "get" and len(t.args) == 1


def test_scorer_can_overrule_the_default_attachment() -> None:
    def prefer_modifier(f: F.Frame) -> float:
        return 1.0 if isinstance(f, F.Task) and f.name == "put" else 0.0

    f = frame("put the ball on the table", ParseContext(scorer=prefer_modifier))
    assert isinstance(f, F.Task) and f.name == "put"
    assert f.args[0].relations[0].preposition == "on"  # type: ignore[attr-defined]


# ---- noun phrases --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text,det,kind,n",
    [
        ("pick up the block", "the", "exact", 1),
        ("pick up a block", "a", "exact", 1),
        ("pick up all blocks", "all", "all", None),
        ("pick up every block", "every", "all", None),
        ("pick up both blocks", "both", "exact", 2),
        ("pick up the blocks", "the", "all", None),
        ("pick up some water", "some", "any", None),
        ("pick up two blocks", None, "count", 2),
    ],
)
def test_determiners_and_cardinality(text: str, det: str | None, kind: str, n: int | None) -> None:
    obj = task(text).args[0]
    assert isinstance(obj, F.ObjectFrame)
    assert (obj.determiner, obj.cardinality.kind, obj.cardinality.n) == (det, kind, n)
    assert obj.noun == "block" or obj.noun == "water"


def test_adjectives_and_plural_lemma() -> None:
    obj = task("pick up the big red blocks").args[0]
    assert isinstance(obj, F.ObjectFrame)
    assert obj.noun == "block" and obj.adjectives == ("big", "red")
    assert obj.text == "the big red blocks"


@pytest.mark.parametrize(
    "text,noun",
    [
        ("put the cup on the coffee table", "coffee table"),
        ("put the ice cream in the bowl", "ice cream"),
        ("turn on the stove burner", "stove burner"),
        ("pick up the game controller", "game controller"),
    ],
)
def test_compound_nouns(text: str, noun: str) -> None:
    t = task(text)
    assert noun in nouns(t)


def test_amounts() -> None:
    milk = task("put 1 cup of milk in the pan").args[0]
    assert isinstance(milk, F.ObjectFrame)
    assert (milk.noun, milk.amount) == ("milk", "1 cup")
    pretzels = task("give me a bag of pretzels").args[0]
    assert isinstance(pretzels, F.ObjectFrame)
    assert (pretzels.noun, pretzels.amount) == ("pretzel", "bag")


def test_quantifier_of() -> None:
    obj = task("place all of the couches near the wall").args[0]
    assert isinstance(obj, F.ObjectFrame)
    assert (obj.noun, obj.cardinality.kind) == ("couch", "all")


def test_possessives() -> None:
    lid = task("take the pot's lid").args[0]
    assert isinstance(lid, F.ObjectFrame) and lid.noun == "lid"
    assert lid.relations[0].preposition == "of" and lid.relations[0].object.noun == "pot"
    gripper = task("open your gripper").args[0]
    assert isinstance(gripper, F.ObjectFrame)
    assert isinstance(gripper.relations[0].object, F.Agent)


def test_relative_clause_negated_adjective() -> None:
    obj = task("pick up the block that is not red").args[0]
    assert isinstance(obj, F.ObjectFrame)
    assert obj.negated_adjectives == ("red",)


def test_object_set() -> None:
    t = task("throw out the bottle , can and chips")
    assert t.name == "throw_out"
    (s,) = t.args
    assert isinstance(s, F.SetFrame) and s.connective == "and"
    assert [i.noun for i in s.items] == ["bottle", "can", "chip"]
    s2 = task("bring the coke or the beer").args[0]
    assert isinstance(s2, F.SetFrame) and s2.connective == "or"


# ---- anaphora and ellipsis -----------------------------------------------------------------------


def test_it_resolves_to_earlier_object() -> None:
    f = frame("get a pot and fill it with water")
    assert isinstance(f, F.Sequence)
    fill = f.children[1]
    assert isinstance(fill, F.Task) and fill.name == "fill_with"
    it = fill.args[0]
    assert isinstance(it, F.Anaphora) and it.word == "it"
    assert it.resolved.noun == "pot"


def test_them_resolves_to_a_set() -> None:
    f = frame("take all cups and plates and put them in the sink")
    assert isinstance(f, F.Sequence)
    them = f.children[1].args[0]  # type: ignore[attr-defined]
    assert isinstance(them, F.Anaphora) and isinstance(them.resolved, F.SetFrame)


def test_unresolved_pronoun_and_topic() -> None:
    t = task("pour it into the mug")
    assert isinstance(t.args[0], F.Anaphora) and t.args[0].resolved is None
    topic = F.ObjectFrame(noun="coffee", determiner="the")
    f = frame("pour it into the mug", ParseContext(topic=topic))
    assert f.args[0].resolved == topic  # type: ignore[attr-defined]


def test_ellipsis() -> None:
    f = frame("take the cup and place in the sink")
    assert isinstance(f, F.Sequence)
    place = f.children[1]
    assert isinstance(place, F.Task) and place.name == "place_in"
    gap = place.args[0]
    assert isinstance(gap, F.Anaphora) and gap.word == ""
    assert gap.resolved.noun == "cup"
    alone = task("place in the sink")
    assert isinstance(alone.args[0], F.Anaphora) and alone.args[0].resolved is None


def test_you_and_me() -> None:
    t = task("bring me the cup")
    assert isinstance(t.args[1], F.Speaker)
    other = task("bring the cup to me")
    assert (other.name, other.args[0].to_dict()["noun"], other.args[1]) == (
        "bring_to",
        "cup",
        F.Speaker(),
    )


# ---- control -------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "pick up the block and put it in the bin",
        "pick up the block then put it in the bin",
        "pick up the block , put it in the bin",
        "pick up the block , after that put it in the bin",
        "pick up the block put it in the bin",
    ],
)
def test_sequences(text: str) -> None:
    f = frame(text)
    assert isinstance(f, F.Sequence)
    assert [c.name for c in f.children] == ["pick_up", "put_in"]  # type: ignore[attr-defined]


def test_sequences_are_flat() -> None:
    f = frame("open the fridge , take the milk and then close the fridge")
    assert isinstance(f, F.Sequence) and len(f.children) == 3


def test_selector() -> None:
    f = frame("take the cup or take the mug")
    assert isinstance(f, F.Selector) and len(f.children) == 2


def test_if_before_and_after() -> None:
    for text in (
        "if the block is red put it in the bin",
        "put it in the bin if it is red",
        "if the block is red , then put it in the bin",
    ):
        f = frame(text)
        assert isinstance(f, F.If) and f.else_ is None, text
        assert isinstance(f.condition, F.Assertion) and f.condition.property == {"adjective": "red"}
        assert isinstance(f.then, F.Task) and f.then.name == "put_in"


def test_if_else() -> None:
    f = frame("if the cup is full pour it into the sink otherwise fill it with water")
    assert isinstance(f, F.If)
    assert f.then.name == "pour_in" and f.else_.name == "fill_with"


@pytest.mark.parametrize(
    "text,persistent",
    [
        ("when the water is boiling , turn the stove off", False),
        ("once the water boils turn off the oven", False),
        ("as soon as the water boils , turn off the oven", False),
        ("whenever you see a block , pick it up", True),
        ("every time you see a block pick it up", True),
    ],
)
def test_when(text: str, persistent: bool) -> None:
    f = frame(text)
    assert isinstance(f, F.When) and f.persistent is persistent
    assert f.body.name in ("turn_off", "pick_up")


def test_until_and_while() -> None:
    f = frame("pour the chips into the bowl until it is full")
    assert isinstance(f, F.Until) and f.body.name == "pour_in"
    f = frame("until the cup is full pour water into it")
    assert isinstance(f, F.Until)
    f = frame("while the water is cold heat the pot")
    assert isinstance(f, F.While)


@pytest.mark.parametrize(
    "text,times",
    [
        ("stir the soup three times", 3),
        ("stir the soup twice", 2),
        ("stir the soup 5 times", 5),
        ("repeatedly stir the soup", None),
        ("stir the soup continuously", None),
        ("keep stirring the soup", None),
        ("stir the soup forever", None),
    ],
)
def test_repeat(text: str, times: int | None) -> None:
    f = frame(text)
    assert isinstance(f, F.Repeat) and f.times == times
    assert f.body.name == "stir"


@pytest.mark.parametrize(
    "text,seconds",
    [
        ("stir the soup for 30 minutes", 1800),
        ("stir the soup for 10 seconds", 10),
        ("stir the soup for an hour", 3600),
        ("stir the soup for 5 min", 300),
    ],
)
def test_for_duration(text: str, seconds: float) -> None:
    f = frame(text)
    assert isinstance(f, F.ForDuration) and f.seconds == seconds


@pytest.mark.parametrize(
    "text", ["do not touch the red block", "don't touch the red block", "never touch the red block"]
)
def test_negated_task(text: str) -> None:
    t = task(text)
    assert t.negated and t.name == "touch"


def test_conditions() -> None:
    c = frame("if the cup is not full fill it").condition  # type: ignore[attr-defined]
    assert isinstance(c, F.Assertion) and c.negated
    c = frame("if the block is on the table pick it up").condition  # type: ignore[attr-defined]
    assert c.property["preposition"] == "on" and c.property["object"].noun == "table"
    c = frame("when the water boils turn off the oven").condition  # type: ignore[attr-defined]
    assert c.property == {"adjective": "boiling"}
    c = frame("when the kettle is boiling turn off the oven").condition  # type: ignore[attr-defined]
    assert c.property == {"adjective": "boiling"}
    c = frame("if you see a block on the table pick it up").condition  # type: ignore[attr-defined]
    assert isinstance(c, F.Task) and c.name == "see"


# ---- dialogue ------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text,cls",
    [
        ("yes", F.Affirmative),
        ("yeah", F.Affirmative),
        ("ok", F.Affirmative),
        ("no", F.Negative),
        ("nope", F.Negative),
        ("try", F.Terminal),
        ("done", F.Terminal),
        ("that's it", F.Terminal),
        ("that is it", F.Terminal),
        ("that's all", F.Terminal),
        ("stop", F.Cancel),
        ("never mind", F.Cancel),
    ],
)
def test_dialogue_words(text: str, cls: type) -> None:
    assert isinstance(frame(text), cls)


def test_questions() -> None:
    q = frame("how do you put the block away?")
    assert isinstance(q, F.Question) and q.kind == "how"
    assert q.task.name == "put_away"
    q = frame("how do I put the block away")
    assert isinstance(q, F.Question) and q.kind == "how"
    q = frame("what are you doing?")
    assert isinstance(q, F.Question) and q.kind == "what_doing"
    q = frame("where is the kitchen?")
    assert isinstance(q, F.Question) and q.kind == "other"


def test_forget() -> None:
    f = frame("forget how to put the block away")
    assert isinstance(f, F.Forget) and f.task.name == "put_away"


def test_statement_and_told_assertion() -> None:
    s = frame("this is the kitchen")
    assert s == F.Statement(
        "is",
        (
            F.ObjectFrame(noun="this", determiner="this", text="this"),
            F.ObjectFrame(noun="kitchen", determiner="the", text="the kitchen"),
        ),
        "this is the kitchen",
    )
    a = frame("the block is red")
    assert isinstance(a, F.Assertion) and a.told and a.property == {"adjective": "red"}


@pytest.mark.parametrize(
    "text,noun", [("the red one", "one"), ("the one on the left", "one"), ("the red ball", "ball")]
)
def test_bare_noun_phrase(text: str, noun: str) -> None:
    f = frame(text)
    assert isinstance(f, F.ObjectFrame) and f.noun == noun


# ---- messy input and errors ----------------------------------------------------------------------


def test_fillers_are_ignored() -> None:
    assert task("please now just pick up the block").name == "pick_up"
    assert task("carefully pick up the block").name == "pick_up"


def test_unknown_word_as_noun() -> None:
    assert nouns(task("put the farcrygamecd in the xbox")) == ["farcrygamecd", "xbox"]


def test_unknown_word_error() -> None:
    res = parse("frobnicate")  # alone: no place for it in the syntax
    assert not res.ok and res.error is not None
    assert res.error.kind == "UnknownWord" and res.error.span == (0, 10)
    assert res.error.message == "Sorry, I don't know the word 'frobnicate'."


def test_unparseable_error_has_position() -> None:
    res = parse("the the on of")
    assert not res.ok and res.error is not None and res.error.kind == "Unparseable"
    assert res.error.span is not None


def test_input_too_long() -> None:
    res = parse("pick up the block " * 60)
    assert res.error is not None and res.error.kind == "InputTooLong"


@pytest.mark.parametrize("text", ["", "   ", "\x00\x01", "?!", "🤖 pick up the block", "a" * 5000])
def test_odd_inputs_never_raise(text: str) -> None:
    res = parse(text)
    assert isinstance(res, ParseResult)
    assert res.ok or res.error is not None
    assert not (res.error is not None and res.error.details.get("internal"))


def test_to_dict_shape() -> None:
    d = parse("pick up the block").to_dict()
    assert set(d) == {"utterance", "ok", "frame", "parse_ms", "error"}
    assert d["ok"] is True and d["frame"]["type"] == "task" and d["error"] is None
    bad = parse("frobnicate").to_dict()
    assert bad["ok"] is False and bad["frame"] is None and bad["error"]["kind"] == "UnknownWord"


def test_parser_instance_with_explicit_lexicon() -> None:
    from lingua_bt.language.lexicon.wordnet import default_lexicon

    p = Parser(default_lexicon())
    assert p.parse("pick up the block").ok
