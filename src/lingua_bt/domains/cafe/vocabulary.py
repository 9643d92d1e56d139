"""The café's words for its methods, states and places (``data/vocabulary.yaml``), as the
``goals.derive.Vocabulary`` the goal derivation asks.

Grounding goes through the café's names (``names.py``: the spec's names split into words, WordNet
senses, the alias file) rather than the generic noun match, and one rule of the café's own: an
appliance stands for its control where a method wants the control ("turn up the AC" turns up the
``ACTemperature``, the control whose name begins with the appliance's).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from lingua_bt import frames as F
from lingua_bt.domains.cafe.actions import ROBOT
from lingua_bt.domains.cafe.names import split_name
from lingua_bt.errors import UsageError
from lingua_bt.goals.derive import Accepts, Offer, source_preposition
from lingua_bt.language.config import default_config
from lingua_bt.language.lexicon.senses import LEXFILES
from lingua_bt.memory.method import Condition
from lingua_bt.world.grounding import INDEFINITE, Grounding
from lingua_bt.world.kb import KnowledgeBase

if TYPE_CHECKING:
    from lingua_bt.domains.cafe import Cafe

THINGS = frozenset(LEXFILES.values())
FILE = Path(__file__).resolve().parent / "data" / "vocabulary.yaml"


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class States(_Model):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)
    words_true: list[str] = Field(alias="is")
    words_false: list[str] = Field(alias="not")


class OneAtATime(_Model):
    predicates: list[str]
    same: Literal["first", "none"]


class OfferRule(_Model):
    when: list[str]
    offer: str
    default: str = ""
    applies_to: str = ""


class VocabularyFile(_Model):
    format: Literal[1]
    methods: dict[str, list[str]]
    opposites: dict[str, list[str]]
    idle: list[str]
    states: dict[str, States]
    placements: list[str]
    one_at_a_time: list[OneAtATime]
    offers: list[OfferRule]


def load_file(path: Path = FILE) -> VocabularyFile:
    try:
        return VocabularyFile.model_validate(yaml.safe_load(path.read_text(encoding="utf-8")))
    except ValidationError as err:
        first = err.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        raise UsageError(f"{path}: {where}: {first['msg']}") from None


class CafeVocabulary:
    """The café's ``Vocabulary`` (see ``goals.derive``)."""

    def __init__(self, cafe: Cafe, path: Path = FILE) -> None:
        self.cafe, self.data = cafe, load_file(path)
        self._verbs: dict[str, list[tuple[str, bool]]] = {}
        for opposite, table in ((False, self.data.methods), (True, self.data.opposites)):
            for label, verbs in table.items():
                for verb in verbs:
                    self._verbs.setdefault(verb, []).append((label, opposite))

    # --- methods ----------------------------------------------------------------------------
    def methods(self, task: F.Task) -> list[tuple[str, bool]]:
        """The methods of the verb with the preposition of a place it takes from ("clear off"),
        with its particle ("turn on"), then of the verb alone."""
        keys = [f"{task.verb} {task.particle}"] if task.particle else []
        source = source_preposition(task)
        if source is not None:  # "take X off P": the verb with its preposition first
            keys.insert(0, f"{task.verb} {source}")
        keys.append(task.verb)
        found = [m for key in keys for m in self._verbs.get(key, [])]
        return list(dict.fromkeys(found))

    def idle(self, task: F.Task) -> bool:
        """ "wait (there)": a verb of staying with no place asks for nothing to change."""
        words = f"{task.verb} {task.particle}" if task.particle else task.verb
        return not task.args and (words in self.data.idle or task.verb in self.data.idle)

    # --- things -------------------------------------------------------------------------------
    def ground(self, frame: F.Frame, kb: KnowledgeBase, accepts: Accepts) -> Grounding:
        match frame:
            case F.Speaker():
                return Grounding(
                    "you", tuple(t.id for t in kb.things("person") if accepts(t.id)), 1
                )
            case F.Agent():
                return Grounding("me", (ROBOT,) if accepts(ROBOT) else (), 1)
            case F.Ref(ids=ids):
                return Grounding(frame.noun, tuple(i for i in ids if accepts(i)), len(ids))
            case F.ObjectFrame():
                return self._object(frame, kb, accepts)
            case F.SetFrame(items=items, connective=connective):
                parts = [self.ground(i, kb, accepts) for i in items]
                found = tuple(dict.fromkeys(c for p in parts for c in p.candidates))
                return Grounding(
                    str(frame), found, None if connective == "and" else 1, connective == "or"
                )
        return Grounding(str(frame), (), 1)

    def _object(self, frame: F.ObjectFrame, kb: KnowledgeBase, accepts: Accepts) -> Grounding:
        names = self.cafe.names
        found = names.match(frame, accepts)
        if not found:  # an appliance for its control: "turn up the AC"
            found = tuple(
                c
                for a in names.match(frame, lambda t: t in kb)
                for c in self._controls(a, kb)
                if accepts(c)
            )
        card = frame.cardinality
        wanted = None if card.kind == "all" else (card.n or 1)
        indefinite = card.kind == "any" or frame.determiner in INDEFINITE
        if not found:  # "turn everything off", "all the appliances": each thing of the kind
            found = tuple(t for t in self._of_kind(frame.noun, kb) if accepts(t))
            indefinite = indefinite and card.kind != "all"
        return Grounding(frame.noun, found, wanted, indefinite)

    def _of_kind(self, noun: str, kb: KnowledgeBase) -> list[str]:
        """The things a word of no name stands for: a word standing for any thing
        ("everything", "anything") the café's fixed things (appliances, furniture...: "bring
        everything" is no waiter's request, so not its items); the name of one of the spec's
        kinds ("appliance", "furniture") its objects."""
        if noun in default_config().words.pronoun_nouns:
            items = set(self.cafe.spec.objects.get("items", ()))
            return [t for t in self.cafe.objects() if t in kb and t not in items]
        kinds = {k for k in self.cafe.spec.objects if split_name(k)[0] == [noun]}
        return [t for k in kinds for t in self.cafe.spec.objects[k] if t in kb]

    def _controls(self, appliance: str, kb: KnowledgeBase) -> list[str]:
        words = split_name(appliance)[0]
        return [
            t.id
            for t in kb.things("control")
            if split_name(t.id)[0][: len(words)] == words and t.id != appliance
        ]

    def name(self, thing: str, kb: KnowledgeBase) -> str:
        return self.cafe.names.spoken(thing) if thing in self.cafe.names.names else thing

    def act(self, noun: str) -> str | None:
        """A noun whose commonest WordNet sense is no thing one hands over (``LEXFILES``: "a
        wipe" is an act), said as a verb of a method ("wipe" cleans); "a mop", first of all a
        tool, is a thing asked for."""
        senses = self.cafe.names.senses.synsets(noun)
        if not senses or self.cafe.names.senses.lexfile(senses[0]) in THINGS:
            return None
        return noun if self._verbs.get(noun) else None

    # --- states and places ----------------------------------------------------------------------
    def state(self, subject: str, word: str, kb: KnowledgeBase) -> Condition | None:
        for predicate, words in self.data.states.items():
            for value in (True, False):
                if word not in (words.words_true if value else words.words_false):
                    continue
                for thing in (subject, *self._controls(subject, kb)):
                    if self._fits(predicate, (thing,)):
                        return Condition(predicate, (thing,), not value)
        return None

    def placement(
        self, subject: str, preposition: str, place: str, kb: KnowledgeBase
    ) -> Condition | None:
        if preposition not in self.data.placements:
            return None
        if subject == ROBOT:
            return Condition("RobotNear", (place,)) if self._fits("RobotNear", (place,)) else None
        return Condition("On", (subject, place)) if self._fits("On", (subject, place)) else None

    def _fits(self, predicate: str, terms: tuple[str, ...]) -> bool:
        """Whether an atom is one of the spec's: each term in its argument's list."""
        kinds = self.cafe.spec.predicates.get(predicate)
        objects = self.cafe.spec.objects
        return (
            kinds is not None
            and len(kinds) == len(terms)
            and all(t in objects.get(k, ()) for t, k in zip(terms, kinds, strict=True))
        )

    def supersedes(self, later: Condition, earlier: Condition) -> bool:
        for group in self.data.one_at_a_time:
            both = later.predicate in group.predicates and earlier.predicate in group.predicates
            if both and (group.same == "none" or later.terms[:1] == earlier.terms[:1]):
                return (later.predicate, later.terms) != (earlier.predicate, earlier.terms)
        return False

    # --- told states --------------------------------------------------------------------------
    def offer(self, told: F.Frame, kb: KnowledgeBase) -> Offer | str | None:
        """An offer for the first state word of what was told that an offer rule knows."""
        words = re.findall(r"[a-z]+", _text(told).lower())
        for rule in self.data.offers:
            if not set(words) & set(rule.when):
                continue
            it = rule.default
            subject = _subject(told)
            if rule.applies_to and isinstance(subject, F.ObjectFrame):
                found = self.cafe.names.match(subject, _holds(kb, rule.applies_to))
                if len(found) == 1:
                    it = f"the {self.name(found[0], kb)}"
            words_offered = rule.offer.replace("{it}", it)
            return Offer(f"Shall I {words_offered}?", words_offered)
        return "I'm sorry, that is not something I can change."


def _holds(kb: KnowledgeBase, predicate: str) -> Accepts:
    return lambda thing: kb.holds(predicate, thing)


def _subject(frame: F.Frame) -> F.Frame | None:
    if isinstance(frame, F.Assertion):
        return frame.subject
    if isinstance(frame, F.Statement) and frame.args:
        return frame.args[0]
    return None


def _text(frame: F.Frame) -> str:
    if isinstance(frame, F.Statement):
        return frame.text or " ".join(str(a) for a in frame.args)
    if isinstance(frame, F.Assertion):
        prop = frame.property
        return f"{frame.subject} {prop.get('adjective', '')} {prop.get('object', '')}"
    return str(frame)
