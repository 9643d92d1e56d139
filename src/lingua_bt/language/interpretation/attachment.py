"""Prepositional-phrase attachment: candidate readings of a clause and their default scores.

The grammar attaches PPs greedily (each noun phrase takes every PP after it). Here the PPs of a
clause
are flattened back into a chain, in sentence order, and each PP gets a target: the verb (it becomes
an argument and part of the method name: put_on) or a noun phrase before it (it describes that
object: "the ball on the table"). Targets are limited to the verb, the clause's object and the noun
phrase just before the PP (no crossing attachments), and the chain to ``MAX_CHAIN`` PPs (later ones
stay with the noun before them), so a clause has at most 3**MAX_CHAIN candidates.

Default scores, used alone or behind the dialogue's AttachmentScorer, come from:
- verb classes in closed_class.yaml: destination verbs (put, place, pour, move, bring...) take a
  directional PP as argument; complete-object verbs (pick up, take, grab, get...) leave "on the
  table",
  "from the fridge" to the object, but still take "to ...";
- creation verbs (make, prepare...) take the PP right after their object: what is made is not yet
  anywhere, so the PP cannot describe it;
- the lexicon's verb frames (takes_pp, transitivity);
- general preferences: "of" binds to the noun before it; a bare number ("to 50") goes to the verb;
  a verb rarely takes two PPs; with a source and a destination the verb takes the destination
  and the source describes the object (docs/notation.md), and so does a place before a "to" goal
  ("everything on the floor to the shelf"); a with-verb's "with" phrase is its argument, not a
  modifier of the object.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from itertools import product

from lingua_bt.language.lexicon.closed_class import closed_class
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.semantics.drafts import NP, PP, NPList, TaskD

MAX_CHAIN = 3
_SOURCE_OR_GOAL = frozenset({"to", "from", "out_of", "off", "off_of", "for"})
_SOURCES = frozenset({"from", "out_of", "off_of"})
VERB = -1  # target of a PP attached to the verb


@dataclass(frozen=True)
class Attachment:
    """One reading: ``targets[j]`` is VERB or the index of the anchor PP j modifies."""

    targets: tuple[int, ...]
    score: float


@dataclass
class Chain:
    """The flattened PPs of a clause; anchors[0] is the object or None, anchor j+1: PP j's NP."""

    pps: list[PP]
    anchors: list[NP | NPList | None]


@lru_cache(maxsize=1)
def _classes() -> dict[str, frozenset[str]]:
    data = closed_class().data
    keys = (
        "pp_verbs",
        "complete_object_verbs",
        "motion_verbs",
        "directional_prepositions",
        "with_verbs",
        "creation_verbs",
    )
    return {k: frozenset(data[k]) for k in keys}


def flatten(task: TaskD) -> Chain:
    """Take every PP out of the clause's noun phrases, in sentence order."""
    pps: list[PP] = []

    def walk(x: NP | NPList) -> None:
        last = x.items[-1] if isinstance(x, NPList) else x
        found, last.pps = last.pps, []
        for pp in found:
            pps.append(pp)
            walk(pp.np)

    obj = task.objs[-1] if task.objs else None
    if obj is not None:
        walk(obj)
    for pp in task.pps:
        pps.append(pp)
        walk(pp.np)
    task.pps = []
    pps.sort(key=lambda p: p.start)
    return Chain(pps, [obj, *(p.np for p in pps)])


def candidates(task: TaskD, chain: Chain, lexicon: Lexicon) -> list[Attachment]:
    """All bounded attachments of the chain, best default score first."""
    options: list[list[int]] = []
    has_obj = chain.anchors[0] is not None
    for j, pp in enumerate(chain.pps):
        before = j if j > 0 else 0  # anchor just before PP j
        if j >= MAX_CHAIN or pp.prep == "of":
            opts = [before] if (j > 0 or has_obj) else [VERB]
        else:
            opts = [VERB]
            if j > 0 or has_obj:
                opts.append(before)
            if j > 0 and has_obj and before != 0:
                opts.append(0)
        options.append(opts)
    out = [Attachment(t, score(task, chain, t, lexicon)) for t in product(*options)]
    out.sort(key=lambda a: -a.score)
    return out or [Attachment((), 0.0)]


def score(task: TaskD, chain: Chain, targets: tuple[int, ...], lexicon: Lexicon) -> float:
    """Default plausibility of one attachment (higher is better)."""
    cls = _classes()
    verb = task.verb
    has_obj = bool(task.objs)
    info = lexicon.verb(f"{verb} {task.particles[0]}" if task.particles else verb) or lexicon.verb(
        verb
    )
    total = 0.0
    verb_preps = [chain.pps[j].prep for j, t in enumerate(targets) if t == VERB]
    goal_to_verb = any(
        p not in _SOURCES and p in cls["directional_prepositions"] for p in verb_preps
    )
    instrument = task.using is not None  # "using X" already names the instrument
    for j, t in enumerate(targets):
        prep = chain.pps[j].prep
        if t != VERB:
            total += 3.0 if prep == "of" else 0.0
            if prep == "with" and verb in cls["with_verbs"]:
                total -= 1.0  # "fill the kettle with water ...": the content is the verb's
            if prep in _SOURCES and goal_to_verb:
                total += 1.5  # source and destination: the source describes the object
            elif prep in cls["directional_prepositions"] and _goal_after(chain, targets, j):
                total += 1.5  # "move everything on the floor to the shelf": where it is now
            if _is_value(chain.pps[j].np):
                total -= 2.0  # "increase the volume to 50": a value is where the verb goes
            # a modifier of the noun just before reads more naturally than a far one
            total -= 0.3 if (j > 0 and t == 0) else 0.0
            continue
        s = 0.0
        directional = prep in cls["directional_prepositions"]
        if verb in cls["creation_verbs"] and has_obj and j == 0 and not instrument:
            s += 1.5  # "make eggs on the stove": a thing being made is not yet anywhere
        elif prep == "with":
            s += 1.5 if verb in cls["with_verbs"] else -0.5
        elif verb in cls["complete_object_verbs"] and has_obj:
            # "take the mug from the microwave" names a source; "on the table" describes the mug
            s += 1.0 if prep in _SOURCE_OR_GOAL else -1.5
        elif verb in cls["pp_verbs"] or verb in cls["motion_verbs"]:
            s += 2.0 if directional else 0.3
        elif info is not None and info.takes_pp and prep in ("to", "in", "from", "toward"):
            s += 0.5
        else:
            s -= 0.5
        if not has_obj and j == 0:
            s += 1.0
        total += s
    if len(verb_preps) > 1:
        total -= 2.5 * (len(verb_preps) - 1)
    return total


def _is_value(np: NP | NPList) -> bool:
    """A bare number ("to 50"): a setting or amount, never a thing another noun is near."""
    return isinstance(np, NP) and np.kind == "object" and np.lemma.replace(".", "", 1).isdigit()


def _goal_after(chain: Chain, targets: tuple[int, ...], j: int) -> bool:
    """Whether a later PP is the verb's "to" goal: PP ``j``, a place, is then where it starts."""
    return chain.pps[j].prep != "to" and any(
        chain.pps[k].prep == "to" and targets[k] == VERB for k in range(j + 1, len(targets))
    )
