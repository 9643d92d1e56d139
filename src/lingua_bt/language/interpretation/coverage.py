"""Coverage: every word of an utterance is accounted for by the frame made of it.

A reading that leaves a word out does something other than what was asked ("put the cup on the
shelf in the cupboard" read without its last phrase puts the cup somewhere else), so the parser
checks every reading it returns. The check is made on the frame itself, not on the steps that
built it, so a word lost anywhere (tagging, grammar, semantics, building) is caught:

- the frame is taken apart into *slots*, the words it carries and where: a task's verb, particle
  and prepositions, an object's noun, adjectives, determiner, number and relations, a condition's
  property, the connective of a set, and one structure slot per control node (an ``If`` accounts
  for "if" and "unless", a ``Repeat`` for "twice" and "3 times", a negation for "not" and
  "never");
- each word of the chosen parse is matched, in sentence order, to an unused slot carrying its
  lemma (or, for a control word, to the node it stands for). Words that only shape the structure
  ("and", "the", "is", "to", "of", punctuation) need no slot;
- a word the search skipped is accounted for by the reason it was skipped: a filler ("please"),
  the serial "go" of "go get", a name addressing the robot, a redundant "to", a bound on a
  duration that the duration keeps. A skipped adverb, a stranded preposition or a distance carry
  meaning the frame does not hold, so they count as dropped.

The result maps every token span to the frame part that consumed it (``Use.part``), or to ""
when nothing did. A word used twice in a frame (gapping copies a task's objects) may cover one
word of the input each time; the match is by word, so it finds lost words, not misattached ones.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass

from lark import Token, Tree

from lingua_bt import frames as F
from lingua_bt.language.config import Words
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.syntax.tagging import Alt

# Terminals that shape the structure: accounted for by the frame's shape, no slot of their own.
_STRUCTURE = frozenset(
    {
        "AND",
        "NPAND",
        "COMMA",
        "NPCOMMA",
        "THEN",
        "GLUE",
        "GAPAND",
        "STOP",
        "QMARK",
        "BE",
        "DO",
        "HAVE",
        "TO",
        "TOV",
        "REL",
        "OF",
        "GEN",
        "PLURAL_S",
        "CAND",
        "EXIST",
        "THERE",
        "HOW",
        "WHAT",
        "ENSURE",
        "PURPOSE",
        "BY",
        "BEFORE",
        "AWAIT",
        "USING",
        "KEEP",
        "BEGIN",
        "FORGET",
        "ELSE",
        "DIALOG",
        "AMEND",  # a correction's words: the Correction frame is what they say
        "UNDO",
        "FORGETLAST",
        "PERMIT",  # "you can ...": the task's "may"
        "REDO",  # "do it again", "twice more": the Redo frame is what it says
    }
)
# Control terminals: accounted for by a node of the kind they make (the structure slot named).
_CONTROL = {
    "IF": ("if",),
    "UNLESS": ("if",),
    "WHEN": ("when", "sequence"),  # "after rinsing the cups, ...": one's own step goes first
    "WHENEVER": ("when",),
    "UNTIL": ("until",),
    "WHILE": ("while",),
    "TIMES": ("repeat",),
    "TNUM": ("repeat",),
    "FREQ": ("repeat",),
    "FOREVER": ("repeat",),
    "FOR": ("duration",),
    "DNUM": ("duration",),
    "TIMEUNIT": ("duration",),
    "DELAY": ("duration",),
    "NOT": ("not",),
    "NEVER": ("not",),
    "OR": ("or", "not"),  # "never A or B": both prohibited
    "NPOR": ("or",),
    "CEASE": ("cancel",),
}
# Skipped words that modify their clause: the builder keeps them as the task's adverbs.
MODIFIER_FORMS = frozenset({"RB", "RBR", "RBS", "distance", "stranded", "manner"})
# Frame parts that may hold a verb in its -ing form ("the water boils": "boiling").
_STATES = ("property", "relation", "adjective")
# Why a skipped word carries nothing the frame should hold (tagging forms of skipping readings).
_SKIPPED = {
    "filler": "filler",
    "serial": "serial verb",
    "vocative": "addressee",
    "redundant": "redundant 'to'",
    "bound": "bound of the duration",
}


@dataclass(frozen=True)
class Use:
    """How the words ``[start, end)`` are accounted for: ``part`` is the frame part that holds
    them ("verb", "noun", "if", ...) or why they need none; "" when nothing accounts for them."""

    start: int
    end: int
    word: str
    part: str


@dataclass(frozen=True)
class Coverage:
    uses: tuple[Use, ...]

    @property
    def dropped(self) -> tuple[Use, ...]:
        return tuple(u for u in self.uses if not u.part)


def coverage(
    frame: F.Frame,
    tree: Tree,
    skipped: tuple[tuple[int, int], ...],
    lattice: list[list[Alt]],
    words: list[str],
    lexicon: Lexicon,
    classes: Words,
) -> Coverage:
    """Match every word of one parse to the frame made of it (see the module docstring)."""
    if isinstance(frame, F.Question) and frame.kind in ("other", "what_doing"):
        whole = Use(0, len(words), " ".join(words), "question")  # the robot says it cannot answer
        return Coverage((whole,))
    available: Counter[str] = Counter()
    parts: dict[str, str] = {}
    structure: set[str] = set()
    for key, part in slots(frame):
        if part == "structure":
            structure.add(key)
            continue
        # a state is written in its -ing form ("boils": "boiling"): its lemma counts too
        lemmas = {r.lemma for r in lexicon.readings(key)} if part in _STATES else set()
        for spelling in {key, *lemmas}:
            available[spelling] += 1
            parts.setdefault(spelling, part)
    uses: list[Use] = []
    for pos, k in skipped:
        alt = lattice[pos][k]
        text = " ".join(words[pos : pos + alt.length])
        key = text.replace(" ", "_")
        if (
            text in classes.negative_prefixes
            and words[pos + 1 : pos + 2]
            and words[pos + 1] in _negated_adjectives(frame)
        ):
            part = "negative prefix"  # "the non-green cup": the object's negated adjective
        elif alt.form in MODIFIER_FORMS:  # kept as a task's adverb (or a condition's) if found
            part = "adverb" if available[key] > 0 else ""
            available[key] -= bool(part)
        else:
            part = _SKIPPED.get(alt.form, "")
        uses.append(Use(pos, pos + alt.length, text, part))
    before = ""
    asked = isinstance(frame, F.Question) and frame.kind == "how"
    tokens = sorted(tree.scan_values(lambda v: isinstance(v, Token)), key=lambda t: t.start_pos)
    for tok in tokens:
        if tok.type == "GLUE":
            continue  # a conjunction the search assumed: no word of the input
        pos = int(tok.start_pos or 0)
        alt = lattice[pos][tok.column or 0]
        text = " ".join(words[pos : pos + alt.length])
        if before == "PRON" and tok.type == "PN" and alt.value in classes.floating_quantifiers:
            part = "quantifier of the pronoun"  # "put them all on the desk": all of them
        elif asked and tok.type in ("YOU", "ME"):
            part, asked = "asker", False  # "how do I ...", "how do you ..."
        else:
            part = _part(tok.type, alt, text, classes, lexicon, available, parts, structure)
        uses.append(Use(pos, pos + alt.length, text, part))
        before = tok.type
    uses.sort(key=lambda u: u.start)
    return Coverage(tuple(uses))


def _negated_adjectives(frame: F.Frame) -> set[str]:
    return {a for x in F.walk(frame) if isinstance(x, F.ObjectFrame) for a in x.negated_adjectives}


def _part(
    term: str,
    alt: Alt,
    text: str,
    words: Words,
    lexicon: Lexicon,
    available: Counter[str],
    parts: dict[str, str],
    structure: set[str],
) -> str:
    if term in _STRUCTURE:
        return "structure"
    if term in _CONTROL:
        return next((k for k in _CONTROL[term] if k in structure), "")
    for key in _keys(alt, text, lexicon):
        if available[key] > 0:
            available[key] -= 1
            return parts[key]
    if term == "DET" and alt.value in words.articles:
        return "article"  # "all the cups": the determiner phrase is one determiner
    if term == "YOU":
        return "agent"  # "if you find a cup": the robot, the subject of its own test
    return ""


def _keys(alt: Alt, text: str, lexicon: Lexicon) -> list[str]:
    """The spellings under which a frame may carry one word: its reading's value, the surface
    text, and the lemmas of the surface word."""
    keys = [str(alt.value).replace(" ", "_"), text.replace(" ", "_")]
    keys += [r.lemma for r in lexicon.readings(text)] if " " not in text else []
    return list(dict.fromkeys(keys))


def slots(frame: F.Frame | None) -> Iterator[tuple[str, str]]:
    """The words a frame carries, as (key, part); control nodes give (kind, "structure")."""
    match frame:
        case None:
            return
        case F.Task(verb=verb, particle=particle, args=args, negated=negated, adverbs=adverbs):
            yield from _words(verb, "verb")
            yield from _words(particle, "particle")
            yield from _prepositions(frame)
            if negated:
                yield ("not", "structure")
            for adverb in adverbs:
                yield from _words(adverb, "adverb")
            for arg in args:
                yield from slots(arg)
        case F.Statement(name=name, args=args):
            yield from _words(name, "statement")
            for arg in args:
                yield from slots(arg)
        case F.Assertion(subject=subject, property=prop, negated=negated):
            yield from slots(subject)
            if negated:
                yield ("not", "structure")
            for key in (
                "adjective",
                "preposition",
                "particle",
                "participle",
                "measure",
                "event",
                "arrival",
            ):
                yield from _words(prop.get(key), "property")
            for adverb in prop.get("adverbs", ()):
                yield from _words(adverb, "adverb")
            if isinstance(prop.get("object"), F.Frame):
                yield from slots(prop["object"])
        case F.ObjectFrame():
            yield from _object(frame)
        case F.Anaphora(word=word, resolved=resolved):
            yield from _words(word, "pronoun")
            yield from slots(resolved)  # a scene's object is only mentioned through a pronoun
        case F.Agent():
            yield ("you", "agent")
        case F.Speaker():
            yield ("me", "speaker")
        case F.SetFrame(items=items, connective=connective):
            yield (connective, "structure")
            for item in items:
                yield from slots(item)
        case F.Not(child=child):
            yield ("not", "structure")
            yield from slots(child)
        case F.Sequence(children=children):
            yield ("sequence", "structure")
            for child in children:
                yield from slots(child)
        case F.Selector(children=children):
            yield ("or", "structure")
            for child in children:
                yield from slots(child)
        case F.If(condition=condition, then=then, else_=other):
            yield ("if", "structure")
            yield from slots(condition)
            yield from slots(then)
            yield from slots(other)
        case F.When(condition=condition, body=body):
            yield ("when", "structure")
            yield from slots(condition)
            yield from slots(body)
        case F.While(condition=condition, body=body):
            yield ("while", "structure")
            yield from slots(condition)
            yield from slots(body)
        case F.Until(condition=condition, body=body):
            yield ("until", "structure")
            yield from slots(condition)
            yield from slots(body)
        case F.Repeat(body=body):
            yield ("repeat", "structure")
            yield from slots(body)
        case F.ForDuration(body=body):
            yield ("duration", "structure")
            yield from slots(body)
        case F.Question(task=task) | F.Forget(task=task) | F.Permit(task=task):
            yield from slots(task)
        case F.Cancel(task=task) if task is not None:  # "stop patrolling"
            yield ("cancel", "structure")
            yield from slots(task)
        case F.Correction(step=step):
            yield from slots(step)
        case (
            F.Affirmative()
            | F.Negative()
            | F.Terminal()
            | F.Cancel()
            | F.Redo()
            | F.Param()
            | F.Ref()
        ):
            return  # dialogue words; a parameter or a grounded thing from the dialogue's topic
        case _:
            raise TypeError(f"no slots for frame {frame!r}")


def _object(x: F.ObjectFrame) -> Iterator[tuple[str, str]]:
    yield from _words(x.noun, "noun")
    for adjective in x.adjectives:
        yield from _words(adjective, "adjective")
    for adjective in x.negated_adjectives:
        yield ("not", "structure")
        yield from _words(adjective, "adjective")
    yield from _words(x.determiner, "determiner")
    if x.cardinality.n is not None:
        yield (_number(x.cardinality.n), "number")
    if x.label is not None:  # the number that names it ("table 4", "channel three")
        yield (x.label, "number")
    yield from _words(x.amount, "amount")
    for rel in x.relations:
        if rel.preposition.startswith("not_"):
            yield ("not", "structure")
        yield from _words(rel.preposition.removeprefix("not_"), "relation")
        yield from slots(rel.object)


def _prepositions(task: F.Task) -> Iterator[tuple[str, str]]:
    """The prepositions in a task's method name ("put_next_to": "next_to", "next", "to")."""
    head = "_".join(w for w in [task.verb.replace(" ", "_"), task.particle or ""] if w)
    rest = task.name[len(head) :].strip("_") if task.name.startswith(head) else ""
    if rest:
        yield from _words(rest, "preposition")


def _words(text: str | None, part: str) -> Iterator[tuple[str, str]]:
    """A slot for a whole (multi-word) value and for each run of its words ("chocolate syrup
    bottle" carries the compound "chocolate syrup" as well as "bottle")."""
    if not text:
        return
    pieces = text.replace(" ", "_").split("_")
    for size in range(len(pieces), 0, -1):
        for i in range(len(pieces) - size + 1):
            yield ("_".join(pieces[i : i + size]), part)


def _number(n: float) -> str:
    return str(int(n)) if float(n).is_integer() else str(n)
