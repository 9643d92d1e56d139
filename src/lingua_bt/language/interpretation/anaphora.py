"""Pronouns, bare quantifiers and shared objects: which earlier object a clause refers to.

Drafts are read in sentence order, so a pronoun sees exactly the objects mentioned before it
(``Mention``): "get a pot and fill it with water": "it" is the pot. Earlier clauses'
direct objects come first (most recent first), then their PP objects, with number agreement
("them" prefers a plural or a set; an amount such as "two scoops of ice cream" agrees with
both). Two refinements:

- a verb acting on an apparatus or container (``apparatus_verbs``: close, connect, turn...)
  looks first at where the last clause put things: "put the disc in the tray and close it"
  closes the tray (a source, "take the book from the shelf and open it", is not such a place);
- a bare "some"/"any" leaves its noun unsaid and refers like a pronoun of either number.

``share_objects`` handles the forward case, right-node raising: "peel and throw out the shell".
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from lingua_bt import frames as F
from lingua_bt.language.config import Words
from lingua_bt.language.lexicon.closed_class import ClosedClass
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.semantics.drafts import Control, Seq, TaskD


@dataclass
class Mention:
    """An object a clause mentioned, as a candidate antecedent."""

    frame: F.Frame
    clause: int  # start token of the clause it belongs to
    direct: bool  # a direct object or a condition's subject
    prep: str = ""  # the verb's preposition for a PP object
    kind: bool = False  # only a kind is named ("if there is no bread"): "some", not "it"
    verb: str = ""  # the verb of the clause that named it


def resolve(
    word: str,
    mentions: list[Mention],
    clause: int,
    verb: str,
    topic: F.Frame | None,
    words: Words,
    state: str = "",
) -> F.Anaphora:
    """The antecedent of a pronoun (or bare "some"/"any") in the clause starting at ``clause``;
    ``state`` is what a condition says of it ("until it is full": containers get full)."""
    plural = word in ("them", "they", "these", "those")
    partitive = word in words.partitives
    earlier = [
        m
        for m in mentions
        if m.clause != clause
        and (partitive or not m.kind)
        and not isinstance(m.frame, (F.Agent, F.Speaker))  # "it" is never "you" or "me"
    ]
    ranked = [m for m in reversed(earlier) if m.direct] + [
        m for m in reversed(earlier) if not m.direct
    ]
    if earlier and verb in words.apparatus_verbs:
        # "put the disc in the tray and close it": the place the last clause put things in
        last = earlier[-1].clause
        places = [
            m
            for m in reversed(earlier)
            if m.clause == last and not m.direct and m.prep not in words.not_place_prepositions
        ]
        ranked = places + [m for m in ranked if m not in places]
    if state in words.container_states:
        # "tip the beans into the jar until it is full", "fill the kettle until it is full",
        # "scoop the sand out of the box until it is empty": what gets full or empty is the
        # container things go into or come out of, or the one being filled or emptied
        holds = {"in", *words.source_prepositions}
        containers = [
            m
            for m in ranked
            if (not m.direct and m.prep in holds) or (m.direct and m.verb in words.filling_verbs)
        ]
        ranked = containers + [m for m in ranked if m not in containers]
    for want in (False,) if partitive else (True, False):  # "some": any number
        for m in ranked:
            if not want or _agrees(m.frame, plural):
                return F.Anaphora(word, resolved(m.frame))
    return F.Anaphora(word, topic)


def both(mentions: list[Mention], clause: int) -> F.SetFrame | None:
    """A bare "both": the two objects the last clause before named, if it named exactly two.

    "connect the xbox to the tv and turn both on" turns on the xbox and the tv.
    """
    earlier = [m for m in mentions if m.clause != clause]
    if not earlier:
        return None
    last = [m for m in earlier if m.clause == earlier[-1].clause]
    frames = [resolved(m.frame) or m.frame for m in last]
    if len(frames) == 1 and isinstance(frames[0], F.SetFrame):
        frames = list(frames[0].items)  # "pick up the cup and the plate and wash both"
    if len(frames) != 2 or any(isinstance(f, F.SetFrame) for f in frames):
        return None
    return F.SetFrame(tuple(frames), "and")


def share_objects(s: Seq, words: list[str], lexicon: Lexicon, closed: ClosedClass) -> None:
    """Right-node raising: "peel and throw out the shell" peels the shell too.

    A bare transitive verb (a particle may go with it: "turn on and check the oven") joined
    by just "and" to a clause with an object shares that object (ellipsis otherwise looks
    back, and there is nothing before the first clause to look at), and the modifiers after
    that object apply to both: "lock and unlock the door twice" repeats the pair. Verbs of
    motion or waiting and control words keep no object: "wait and pick up the cup", "stop and
    pick up the cup".
    """
    classes = closed.words
    for k in range(len(s.items) - 1):
        bare, wrapped = s.items[k], s.items[k + 1]
        nxt = _innermost(wrapped)
        if not (isinstance(bare, TaskD) and isinstance(nxt, TaskD)) or s.conns[k] != "seq":
            continue
        if bare.objs or bare.pps or bare.using is not None or not nxt.objs:
            continue
        if nxt.start - bare.end > 1 or words[bare.end : nxt.start] not in ([], ["and"]):
            continue
        info = lexicon.verb(bare.verb)
        if info is None or not info.transitive or bare.verb in classes.motion_verbs:
            continue
        if bare.verb in classes.sensing_verbs or words[bare.start] in closed.by_first:
            continue  # "stop and pick up the cup": a control/dialogue word, not "stop the cup"
        bare.objs = [nxt.objs[0]]
        if wrapped is not nxt:  # the modifiers after the shared object cover both verbs
            s.items[k : k + 2] = [_around(wrapped, Seq([bare, nxt], ["seq"]))]
            s.conns[k : k + 1] = []
            return share_objects(s, words, lexicon, closed)
    return None


def _innermost(item: Any) -> Any:
    """The task a chain of post-modifiers wraps ("unlock the door twice": the unlocking)."""
    while _modifies(item):
        item = item.body
        if isinstance(item, Seq) and len(item.items) == 1:
            item = item.items[0]
    return item


def _around(item: Any, new: Any) -> Any:
    """``item`` with the task its post-modifiers wrap replaced by ``new``."""
    if not _modifies(item):
        return new
    child = item.body
    if isinstance(child, Seq) and len(child.items) == 1:
        child.items[0] = _around(child.items[0], new)
    else:
        item.body = _around(child, new)
    return item


def _modifies(item: Any) -> bool:
    """Whether ``item`` is a modifier said after its task ("twice", "until ...", "for ...")."""
    return isinstance(item, Control) and (item.post or item.kind in ("repeat", "for"))


def resolved(frame: F.Frame) -> F.Frame | None:
    return frame.resolved if isinstance(frame, F.Anaphora) else frame


def _agrees(frame: F.Frame, plural: bool) -> bool:
    """Number agreement; an amount ("two scoops of ice cream") is "it" as well as "them"."""
    target = resolved(frame) or frame
    if isinstance(target, F.ObjectFrame) and target.amount is not None:
        return True
    return _is_plural(frame) == plural


def _is_plural(frame: F.Frame) -> bool:
    match resolved(frame) or frame:
        case F.SetFrame():
            return True
        case F.ObjectFrame(cardinality=card):
            return card.kind == "all" or (card.n or 1) > 1
    return False  # the robot, the person, a parameter: one thing
