"""Prepositional-phrase attachment: candidate readings of a clause and their default scores.

The grammar attaches PPs greedily (each noun phrase takes every PP after it). Here the PPs of a
clause
are flattened back into a chain, in sentence order, and each PP gets a target: the verb (it becomes
an argument and part of the method name: put_on) or a noun phrase before it (it describes that
object: "the ball on the table"). Targets are limited to the verb, the clause's object and the noun
phrase just before the PP (no crossing attachments), and the chain to ``limits.max_chain`` PPs
(later ones stay with the noun before them), so a clause has at most 3**max_chain candidates.

Default scores (every number a named cost in ``data/costs.yaml``), used alone or behind the
dialogue's AttachmentScorer, come from:
- verb classes in closed_class.yaml: destination verbs (put, place, pour, move, bring...) take a
  directional PP as argument; complete-object verbs (pick up, take, grab, get...) leave "on the
  table",
  "from the fridge" to the object, but still take "to ...";
- creation verbs (make, prepare...) take the PP right after their object: what is made is not yet
  anywhere, so the PP cannot describe it;
- the lexicon's verb frames (takes_pp, transitivity);
- general preferences: "of" binds to the noun before it, an exception ("but", "apart from") to
  the clause's object; a bare number ("to 50") goes to the verb;
  a verb rarely takes two PPs; with a source and a destination the verb takes the destination
  and the source describes the object (docs/notation.md), and so does a place before a goal
  ("everything on the floor to the shelf", "each sock on the bed into the basket"); a
  with-verb's "with" phrase is its argument, not a modifier of the object.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import product

from lingua_bt.language.config import LanguageConfig
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.semantics.drafts import NP, PP, NPList, TaskD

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


def candidates(
    task: TaskD, chain: Chain, lexicon: Lexicon, config: LanguageConfig
) -> list[Attachment]:
    """All bounded attachments of the chain, best default score first."""
    options: list[list[int]] = []
    has_obj = _describable(chain.anchors[0])
    for j, pp in enumerate(chain.pps):
        before = j if j > 0 else 0  # anchor just before PP j
        near = before if _describable(chain.anchors[before]) else None
        if pp.prep == "except" and (has_obj or near is not None):
            # "everything on the counter apart from the plates": what is left out of the object
            opts = [0 if has_obj or near is None else near]
        elif j >= config.limits.max_chain or pp.prep == "of":
            opts = [near] if near is not None else [VERB]
        else:
            opts = [VERB]
            if near is not None:
                opts.append(near)
            if j > 0 and has_obj and before != 0:
                opts.append(0)
        options.append(opts)
    out = [Attachment(t, score(task, chain, t, lexicon, config)) for t in product(*options)]
    out.sort(key=lambda a: -a.score)
    return out or [Attachment((), 0.0)]


def score(
    task: TaskD, chain: Chain, targets: tuple[int, ...], lexicon: Lexicon, config: LanguageConfig
) -> float:
    """Default plausibility of one attachment (higher is better)."""
    w, c = config.words, config.costs
    verb = task.verb
    has_obj = bool(task.objs)
    info = lexicon.verb(f"{verb} {task.particles[0]}" if task.particles else verb) or lexicon.verb(
        verb
    )
    total = 0.0
    verb_preps = [chain.pps[j].prep for j, t in enumerate(targets) if t == VERB]
    goal_to_verb = any(
        p not in w.source_prepositions and p in w.directional_prepositions for p in verb_preps
    )
    instrument = task.using is not None  # "using X" already names the instrument
    discards = " ".join([verb, *task.particles[:1]]) in w.discard_verbs
    for j, t in enumerate(targets):
        prep = chain.pps[j].prep
        if t != VERB:
            total += c.of_to_noun if prep == "of" else 0.0
            if prep == "with" and verb in w.with_verbs:
                total -= c.with_content_to_noun  # "fill the kettle with water": the verb's content
            if prep in w.source_prepositions and goal_to_verb:
                total += c.source_to_noun  # source and destination: the source describes the object
            elif prep in w.directional_prepositions and _goal_after(chain, targets, j):
                total += c.place_before_goal  # "move everything on the floor to the shelf"
            if _is_value(chain.pps[j].np):
                total -= c.value_to_noun  # "increase the volume to 50": a value is the verb's
            # a modifier of the noun just before reads more naturally than a far one
            total -= c.far_noun if (j > 0 and t == 0) else 0.0
            continue
        s = 0.0
        directional = prep in w.directional_prepositions
        if verb in w.creation_verbs and has_obj and j == 0 and not instrument:
            s += c.creation_verb_pp  # "make eggs on the stove": a thing made is not yet anywhere
        elif prep == "with":
            s += c.with_verb if verb in w.with_verbs else -c.with_other_verb
        elif discards and has_obj and not (chain.pps[j].goal or prep == "in"):
            # "throw away the cans on the counter": away is where they go; "on the counter"
            # is where they are (a bin they go "in" or "into" stays a destination)
            s -= c.discard_place
        elif verb in w.complete_object_verbs and has_obj:
            # "take the mug from the microwave" names a source; "on the table" describes the mug
            s += (
                c.complete_object_source
                if prep in w.source_or_goal_prepositions
                else -c.complete_object_other
            )
        elif verb in w.pp_verbs or verb in w.motion_verbs:
            s += c.destination if directional else c.destination_other
        elif info is not None and info.takes_pp and prep in ("to", "in", "from", "toward"):
            s += c.takes_pp
        else:
            s -= c.verb_pp_otherwise
        if not has_obj and j == 0:
            s += c.first_pp_without_object
        total += s
    if len(verb_preps) > 1:
        total -= c.extra_verb_pp * (len(verb_preps) - 1)
    return total


def _describable(anchor: NP | NPList | None) -> bool:
    """Whether a phrase can take a describing PP: a description of a thing, not a pronoun, "you"
    or "me" ("wash it in the sink": the sink is where to wash, "it" needs no locating; "wait for
    me at the entrance": the entrance is where to wait)."""
    last = anchor.items[-1] if isinstance(anchor, NPList) else anchor
    return isinstance(last, NP) and last.kind == "object"


def _is_value(np: NP | NPList) -> bool:
    """A bare number ("to 50"): a setting or amount, never a thing another noun is near."""
    return isinstance(np, NP) and np.kind == "object" and np.lemma.replace(".", "", 1).isdigit()


def _goal_after(chain: Chain, targets: tuple[int, ...], j: int) -> bool:
    """Whether a later PP is the verb's goal ("to", "into", "onto"): PP ``j``, a place said
    before it, is then where the thing is now ("drop each pen on the desk into the drawer")."""
    place = chain.pps[j]
    return (
        not place.goal
        and not isinstance(place.np, NPList)  # "on the table and scoop ice cream into it": a task
        and any(chain.pps[k].goal and targets[k] == VERB for k in range(j + 1, len(targets)))
    )
