"""Tasks named by their words: "do the rounds", "take a break", "have a rest".

Most tasks act on things: in "put the block away" the object grounds in the world and becomes the
method's argument. In "do the rounds" the object names no kind of thing the robot knows (no type
of the world, whether or not one is here; no kind a method takes; no thing, no other name of one):
the verb and the object's words together name the task, and the object is not an argument::

    do the rounds           do(round)     ->  do_round()
    take a short break      take(break)   ->  take_short_break()

The reading is taken when the verb alone has no method for one argument, or is a light verb
(``light_verbs`` in the closed-class data: do, take, have, ...; their meaning is mostly their
object, so "take a break" is not ``take`` even where the robot can take things), or when the robot
was taught the phrase already. Only "verb [particle] object" is read so: "eat on the couch" and
"make a playlist with rock songs" are about the couch and the songs, and so are a description with
relations or an amount ("the rounds of the yard", "a cup of tea") and "everything". A sensed task
(a condition: "when you hear a noise") is left alone, and a known kind that is only absent keeps
its usual answer ("I can't see a green block.").

It is decided here, once per utterance, where the person's words meet the world and the methods:
the lesson then asks "How do I do the rounds?" and stores ``do_round`` with no parameter, a step of
another lesson is stored as ``do_round()``, and "forget how to do the rounds" or "how do you do the
rounds?" find it like any other label. The parser stays world-free (``lingua parse`` gives the
same frame in every world), and Subtrees resolve labels as they always did.
"""

from __future__ import annotations

from dataclasses import replace

from lingua_bt import frames as f
from lingua_bt.language.config import default_config
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.memory.schema import valid_label
from lingua_bt.trees.naming import task_words
from lingua_bt.world.grounding import names_a_kind
from lingua_bt.world.kb import KnowledgeBase

_WORDS = default_config().words  # one list with the parser's


def phrase_task(task: f.Task) -> f.Task | None:
    """The task named by ``task``'s verb and its object's words (the object dropped, the words
    kept in the base form for questions), or None when the task is not "verb [particle] object"
    with a plain description for the object."""
    if len(task.args) != 1 or task.name != "_".join(filter(None, [task.verb, task.particle])):
        return None  # only "verb [particle] object": "eat on the couch" is about a place
    obj = task.args[0]
    if not isinstance(obj, f.ObjectFrame) or obj.relations or obj.amount:
        return None
    if obj.determiner is None and obj.noun in _WORDS.pronoun_nouns:
        return None  # "everything", "something": any thing at all (but "a rest" is a rest)
    label = "_".join([task.name, *(w.replace(" ", "_") for w in (*obj.adjectives, obj.noun))])
    if not valid_label(label):
        return None
    return replace(task, name=label, args=(), text=task_words(task))


def named_task(task: f.Task, methods: MethodRegistry, kb: KnowledgeBase) -> f.Task | None:
    """The task named by ``task``'s words, when that is how it reads in this world (see above)."""
    if task.verb in _WORDS.sensing_verbs:
        return None
    named = phrase_task(task)
    if named is None:
        return None
    obj = task.args[0]
    assert isinstance(obj, f.ObjectFrame)
    if names_a_kind(obj, kb) or obj.noun.replace(" ", "_") in _kinds_acted_on(methods):
        return None
    if methods.resolve(named.name, len(named.args)) is not None:
        return named  # taught before in these words
    if task.verb in _WORDS.light_verbs or methods.resolve(task.name, len(task.args)) is None:
        return named
    return None


def _kinds_acted_on(methods: MethodRegistry) -> set[str]:
    """The kinds the robot's methods take ("ramen" for a household ``make(x: ramen)``): known
    kinds, even in a world that has none of them."""
    return {p.type.replace(" ", "_") for m in methods for p in m.params}


def read_named_tasks(frame: f.Frame, methods: MethodRegistry, kb: KnowledgeBase) -> f.Frame:
    """``frame`` with every task that its words name read so (everything else unchanged)."""

    def read(node: f.Frame) -> f.Frame:
        if isinstance(node, f.Task):
            return named_task(node, methods, kb) or node
        return node

    return f.map_frames(frame, read)
