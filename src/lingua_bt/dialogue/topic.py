"""The topic of the dialogue: what "it", "that" and "the other one" mean in the next utterance.

The topic is the thing the robot last acted on (the session follows the outermost task of each job
as it grounds its arguments), or, before anything ran, the object the last instruction was about.
"The other one" / "the other block" is the one thing of the topic's kind that is not the topic;
"another one" / "another block" is any one more of that kind, the topic left out.
"""

from __future__ import annotations

from dataclasses import replace

from lingua_bt import frames as f
from lingua_bt.world.grounding import GENERIC_NOUNS, ground
from lingua_bt.world.kb import KnowledgeBase

OTHER = "other"
ANOTHER = "another"


def topic_of(frame: f.Frame) -> f.Frame | None:
    """The object an utterance was about: the first argument of its last task."""
    last: f.Frame | None = None
    for node in f.walk(frame):
        match node:
            case f.Task(
                args=(f.Anaphora(resolved=f.ObjectFrame() | f.Ref() | f.SetFrame() as it), *_)
            ):
                last = it
            case f.Task(args=(f.ObjectFrame() | f.Ref() | f.SetFrame() as it, *_)):
                last = it
    return last


def acted_on(kb: KnowledgeBase, thing_id: str) -> f.Ref:
    """The topic after the robot acted on a thing: that very thing."""
    return f.Ref((thing_id,), kb[thing_id].describe() if thing_id in kb else thing_id)


def resolve_other(
    frame: f.Frame, topic: f.Frame | None, kb: KnowledgeBase, used: tuple[str, ...] = ()
) -> f.Frame:
    """Replace "the other one" / "the other block" by what it means after ``topic``: the things
    of the topic's kind (or of the noun) that the topic is not. It is left a plain description
    ("the block") when there is no topic, or when that is not exactly as many things as it asks
    for (the robot then asks which). "Another one" is one of those, whichever: the plain
    description with the topic excepted, and the things ``used`` lately too while that leaves
    one ("put another block in the box" after two went in takes a third). A bare "one" with no
    topic to take the kind from is an unresolved anaphora (the robot says it cannot tell what)."""
    try:
        taken = set(ground(topic, kb).candidates) if topic is not None else set()
    except (TypeError, ValueError):
        taken = set()

    def other(node: f.Frame) -> f.Frame:
        if not isinstance(node, f.ObjectFrame) or not _contrastive(node):
            return node
        noun = node.noun
        if noun in GENERIC_NOUNS and taken:
            noun = kb[sorted(taken)[0]].type
        elif noun in GENERIC_NOUNS:
            return f.Anaphora(node.text or f"{node.determiner} {noun}")
        plain = replace(node, noun=noun, adjectives=tuple(a for a in node.adjectives if a != OTHER))
        if not taken:
            return plain
        if node.determiner == ANOTHER:
            fresh = _excepting(plain, taken | set(used), kb)
            return fresh if ground(fresh, kb).candidates else _excepting(plain, taken, kb)
        found = ground(plain, kb)
        rest = tuple(c for c in found.candidates if c not in taken)
        wanted = found.wanted if found.wanted is not None else len(rest)
        if rest and len(rest) == wanted:
            return f.Ref(rest, kb[rest[0]].describe() if len(rest) == 1 else noun)
        return plain

    return f.map_frames(frame, other)


def _contrastive(node: f.ObjectFrame) -> bool:
    """ "The other one", "another block": a description that leaves out the thing before."""
    return OTHER in node.adjectives or node.determiner == ANOTHER


def _excepting(node: f.ObjectFrame, left_out: set[str], kb: KnowledgeBase) -> f.ObjectFrame:
    """``node`` with the things ``left_out`` excepted ("a block but those")."""
    kept = tuple(sorted(i for i in left_out if i in kb))
    if not kept:
        return node
    excepted = f.Ref(kept, kb[kept[0]].describe() if len(kept) == 1 else node.noun)
    return replace(node, relations=(*node.relations, f.Relation("except", excepted)))
