"""What a condition says of its subject, as the ``property`` of an assertion frame.

A state is an adjective ("full"), a place ("on a shelf"), or a verb's ``-ing`` form ("the water
boils": "boiling"). Whatever follows the state in the condition is part of it, so no word of the
condition is lost:

- a particle is kept beside the state (``particle``): "the cup is picked up" tests ``picked``;
- a prepositional phrase makes the state a relation to its object, named by the state and the
  preposition: "the water comes to a boil" is (``coming_to``, boil), "the backs face away from
  the tv" is (``facing_away_from``, tv), "the tv is tuned to the news" is (``tuned_to``, news);
- a verb's direct object is the object of a relation named by the verb ("the temperature gets
  100 degrees": (``get``, degree)), as before; a state's object likewise ("the robot is holding
  a cup": (``holding``, cup));
- an event after an aspect ("the water has finished boiling") is kept beside the state
  (``event``), which stays the one tested ("finished");
- a participle that only says how a device got into its state ("the tv is turned off") is kept
  beside the state (``participle``), which stays the one tested ("off");
- a degree or measure ("80 percent full") is kept beside it (``measure``), and so are adverbs
  that have no other place ("directly"): ``adverbs``.

Consumers read ``adjective`` or ``preposition`` + ``object``; the other keys only keep the words.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any

from lingua_bt import frames as F
from lingua_bt.language.config import Words
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.semantics.drafts import NP, NPList, Pred

ToFrame = Callable[[NP | NPList], F.Frame]


def state_property(pred: Pred, lexicon: Lexicon, to_frame: ToFrame) -> dict[str, Any]:
    """The ``property`` of an assertion from a predicate draft (see the module docstring)."""
    if pred.kind == "preposition" and pred.obj is not None:
        return {"preposition": pred.value, "object": to_frame(pred.obj)}
    args = pred.args
    objs = list(args.objs) if args is not None else []
    particles = list(args.particles) if args is not None else []
    pps = list(args.pps) if args is not None else []
    verb = pred.kind == "verb"
    state = lexicon.inflect(pred.value, "VBG") if verb else pred.value
    prop: dict[str, Any]
    gerund = _gerund(objs[0], lexicon) if len(objs) == 1 else None
    if gerund is not None:
        # "the water has finished boiling", "the stove is done cooking": the state of the
        # event is tested; the event is kept beside it
        prop = {"adjective": state, "event": gerund}
    elif objs:
        prop = {"preposition": pred.value if verb else state, "object": to_frame(objs[0])}
    elif pps:
        name = "_".join([state, *particles, pps[0].prep.replace(" ", "_")])
        prop = {"preposition": name, "object": to_frame(pps[0].np)}
    else:
        prop = {"adjective": state}
        if particles:  # "the cup is picked up" tests "picked"; the particle stays beside it
            prop["particle"] = "_".join(particles)
    if pred.participle:
        prop["participle"] = pred.participle
    if pred.measure and pred.measure != prop.get("adjective"):
        prop["measure"] = pred.measure
    return prop


def _gerund(obj: NP | NPList, lexicon: Lexicon) -> str | None:
    """The word of a bare -ing form standing as an object ("finished boiling"), else None."""
    if not isinstance(obj, NP) or obj.kind != "object" or obj.det or obj.adjectives or obj.pps:
        return None
    word = obj.text
    if " " in word or not any(r.form == "VBG" for r in lexicon.readings(word)):
        return None
    return word


def negative_quantifier(thing: F.Frame, words: Words, subject: bool) -> tuple[F.Frame, bool, bool]:
    """A thing said with a negative quantifier: (the thing, whether the test is negated, whether
    the quantifier was negative).

    As a condition's subject ("no cup is on the table", "nothing is on the shelf", "nobody is at
    the door", "none of the lights are on") the thing asks for none: cardinality exactly 0, which
    the trees test as "no such thing has the property" and write as the negated assertion. The
    negative word stays in the frame as the determiner ("no", "none", "nothing"); the noun is
    what it stands for (``negative_quantifiers``: nothing is "thing", nobody is "person"). As the
    object of a property ("the jar has no lid") and as a pronoun ("if there is none") the test
    itself is negated: it is not so that the jar has a lid.
    """
    if isinstance(thing, F.Anaphora) and thing.word in words.negative_quantifiers:
        return thing, True, True  # "make coffee if there is none": none of the coffee
    if not isinstance(thing, F.ObjectFrame):
        return thing, False, False
    first = (thing.determiner or "").split(" ")[0]
    noun = words.negative_quantifiers.get(thing.noun)
    if first not in words.negative_quantifiers and not noun:
        return thing, False, False
    card = F.Cardinality("exact", 0) if subject else F.Cardinality("any", None)
    said = thing.noun if noun else thing.determiner
    described = replace(thing, noun=noun or thing.noun, determiner=said, cardinality=card)
    return described, not subject, True


def pred_end(pred: Pred) -> int:
    """Where a predicate's words end (its own end, its arguments', its object's)."""
    ends = [pred.end]
    if pred.args is not None:
        ends.append(pred.args.end)
    if pred.obj is not None:
        ends.append(pred.obj.end)
    return max(ends)
