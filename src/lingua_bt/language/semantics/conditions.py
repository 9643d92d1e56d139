"""Semantics of conditions: the grammar rules ``cond_*`` and ``pred_*`` (mixed into Semantics).

A condition says something of a subject: "the cup is full" (be + adjective), "the block is on the
table" (be + preposition), "the water boils" (a verb: an event), "the bell has rung" (the state a
change left), "you see a block" (one of the robot's own tasks), "there is a cup". Each method
builds a ``Cond`` draft with a ``Pred``; the builder (``interpretation/builder.py``) turns them into
assertions, inflecting a verb into the adjective it tests ("boils" -> "boiling"). Kept apart from
transformer.py so each module reads top to bottom.
"""

from __future__ import annotations

from typing import Any

from lark import Token

from lingua_bt.language.config import Words
from lingua_bt.language.semantics.drafts import NP, Cond, NPList, Pred, TaskD
from lingua_bt.language.semantics.rules import Rules, end_of, start_of


class ConditionRules(Rules):
    """Transformer methods for conditions."""

    def cond_be(self, c: list[Any]) -> Cond:
        return Cond("be", c[0], c[-1], negated=self._negated(c))

    def cond_be_np(self, c: list[Any]) -> Cond:
        np = c[-1]
        return Cond(
            "be",
            c[0],
            Pred("adjective", np.text if isinstance(np, NP) else "thing"),
            negated=self._negated(c),
        )

    def cond_verb(self, c: list[Any]) -> Cond:
        verb = self.alt(c[1]).value
        return Cond("verb", c[0], Pred("verb", verb, args=c[2]))

    def cond_do_not(self, c: list[Any]) -> Cond:
        return Cond("verb", c[0], Pred("verb", self.alt(c[3]).value, args=c[4]), negated=True)

    def cond_have(self, c: list[Any]) -> Cond:
        return Cond("verb", c[0], Pred("verb", "have", args=c[2]))

    def cond_perfect(self, c: list[Any]) -> Cond:
        """'once the soup has cooled': a perfect says the event is over, so what holds is its
        result, the participle ("cooled", "finished"), not the -ing form of an ongoing event."""
        pred = Pred("adjective", self.words[start_of(c[2])], args=c[3])
        pred.end = max(end_of(c[2]), c[3].end)
        return Cond("be", c[0], pred)

    def cond_you(self, c: list[Any]) -> Cond:
        """'if you find a key', 'when you have finished the soup': one of the robot's own tasks."""
        verb, args = c[-2], c[-1]
        return Cond(
            "task",
            None,
            Pred("verb", self.alt(verb).value, args=args),
            task=self.verb_task(verb, args),
        )

    def cond_there(self, c: list[Any]) -> Cond:
        return Cond("there", c[-1], Pred("adjective", "existing"), negated=self._negated(c))

    def cond_bare(self, c: list[Any]) -> Cond:
        verb = self.alt(c[0]).value
        if c[1].objs or c[1].pps:  # "after cleaning the plates": the speaker's own earlier step
            return Cond("task", None, Pred("verb", verb), task=self.verb_task(c[0], c[1]))
        return Cond("be", None, Pred("adjective", self.words[start_of(c[0])]))

    def pred(self, c: list[Any]) -> Pred:
        return c[0]  # type: ignore[no-any-return]

    def pred_adj(self, c: list[Token]) -> Pred:
        return Pred("adjective", " ".join(t.value for t in c), end=end_of(c[-1]))

    def pred_ing(self, c: list[Any]) -> Pred:
        return Pred(
            "adjective", self.words[start_of(c[0])], args=c[1], end=max(end_of(c[0]), c[1].end)
        )

    def pred_done(self, c: list[Any]) -> Pred:
        args = c[1]
        end = max(end_of(c[0]), args.end)
        if (
            isinstance(args, TaskD)
            and args.particles in (["on"], ["off"])
            and not (args.objs or args.pps)
        ):
            # "the lights are turned on", "the tv is switched off": the particle is the device's
            # state; "the cup is picked up" stays "picked" (being up is not what was meant)
            participle = self.words[start_of(c[0])]
            return Pred("adjective", args.particles[0], end=end, participle=participle)
        return Pred("adjective", self.words[start_of(c[0])], args=args, end=end)

    def pred_pp(self, c: list[Any]) -> Pred:
        return Pred("preposition", self.alt(c[0]).value, obj=c[1], end=c[1].end)

    def pred_part(self, c: list[Token]) -> Pred:
        return Pred("adjective", c[0].value, end=end_of(c[0]))

    def pred_measure(self, c: list[Token]) -> Pred:
        # "the cup is 3 inches tall" tests the adjective; with none ("the water is 100 degrees
        # celsius") the measure itself is the property, written as said
        measure = " ".join(self.words[start_of(t)] for t in c if t.type != "ADJ")
        if c[-1].type == "ADJ":
            return Pred("adjective", c[-1].value, measure=measure, end=end_of(c[-1]))
        return Pred("adjective", measure, measure=measure, end=end_of(c[-1]))


def arrival_place(task: TaskD, words: Words) -> NP | NPList | None:
    """ "you reach the office", "you get back to the kitchen", "you arrive at the hallway": the
    place the robot comes to be at (an arrival, the condition "you are at the office" says as a
    change), or None when the clause is not an arrival ("you get the cup")."""
    preps = words.arrival_verbs.get(task.verb)
    if preps is None or set(task.particles) - {"back"} or task.using is not None:
        return None
    if not preps and len(task.objs) == 1 and not task.pps:
        return task.objs[0]
    if preps and not task.objs and len(task.pps) == 1 and task.pps[0].prep in preps:
        return task.pps[0].np
    return None
