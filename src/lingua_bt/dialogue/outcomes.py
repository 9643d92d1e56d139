"""What the robot says when a job ends, and when it gives a job up.

Every top-level job is acknowledged briefly, so silence never hides a failure:

* success, with what is now true thanks to it: the effects of the calls the person asked for
  that hold at the end ("Done: the red block is in the bin."; "Done: the red block is already in
  the bin." when the work was skipped because it was done; "Done (twice): the bell has rung.");
  "Done." when none of its effects is left to report ("patrol until you reach the hallway"); a
  lesson, a told fact, naming a place or a prohibition have said their own piece already ("OK,
  now I know how to ...") and add nothing;
* failure, with the call that failed and why ("I couldn't put the blue block in the box: I can't
  see a blue block.");
* a job stopped for running out of ticks, with what it was doing and what it was waiting for ("I
  stopped putting a block in the bin after 2000 ticks: I was still waiting until the table is
  empty.").
"""

from __future__ import annotations

from collections import Counter
from dataclasses import replace

import py_trees
from py_trees.common import Status

from lingua_bt import messages
from lingua_bt.dialogue import explain
from lingua_bt.frames import ObjectFrame, Ref
from lingua_bt.memory.method import Condition
from lingua_bt.trees.achieve import Achieve
from lingua_bt.trees.conditions import atoms_hold
from lingua_bt.trees.control import Trigger
from lingua_bt.trees.failure import failure_reason
from lingua_bt.trees.loops import ForDuration, Loop, Repeating, calls
from lingua_bt.trees.naming import task_words
from lingua_bt.trees.resolution import thing_name as _name
from lingua_bt.trees.subtree import ForEach, Subtree
from lingua_bt.world.kb import KnowledgeBase

Behaviour = py_trees.behaviour.Behaviour


def job_calls(job: Behaviour) -> list[Subtree]:
    """The calls a job makes itself: "put the red block in the bin and the blue one in the box"
    makes two, whatever their methods do inside."""
    return [job] if isinstance(job, Subtree) else list(calls(job))


def acknowledgement(job: Behaviour, status: Status, kb: KnowledgeBase) -> str | None:
    """What to say when ``job`` has ended with ``status`` (None: nothing worth saying)."""
    if status == Status.FAILURE:
        return failed(job)
    if status != Status.SUCCESS:
        return None
    if isinstance(job, Achieve):  # a request's goal: what of it holds now
        if job.held is None:
            return None  # "That's already the case." was said
        return messages.done(_facts(kb, job.held)[0]) if job.held else messages.done_plain()
    made = job_calls(job)
    if not made or any(c.lesson for c in made) or all(c.task.verb == "be" for c in made):
        return None  # a told fact, a prohibition, a lesson, a name: they answer for themselves
    if isinstance(job, ForDuration):
        return messages.time_up(job.seconds)
    if not any(c.started for c in made):
        return messages.nothing_needed()  # "if C ..." when C was false; "until C" when C was true
    already = all(c.already for c in made)  # nothing needed doing: it was all done
    achieved = [a for n in job.iterate() if isinstance(n, Repeating) for a in n.earlier]
    achieved += [a for c in made for a in c.achieved]
    facts, shown = _facts(kb, achieved, already)
    if not facts:
        return messages.done_plain()
    runs = None
    if isinstance(job, Loop) and job.kind == "repeat" and job.times and job.runs > shown:
        runs = job.runs  # "Done (twice): the bell has rung.": one fact, two rings
    return messages.done(facts, runs=runs)


def failed(job: Behaviour) -> str:
    """ "I couldn't <the call that failed>: <why>." The reason alone when no call failed, when
    the call is a statement ("this is the kitchen"), or when the reason already says what was
    not done ("OK, I won't pick up the block.")."""
    reason = failure_reason(job) or messages.could_not_do()
    call = _failed_call(job)
    if call is None or call.task.verb == "be":
        return reason
    partly = _partly_done(call, reason)
    if partly is not None:
        return partly
    words = task_words(call.named_task())
    if words.lower() in reason.lower():
        return reason
    return messages.task_failed(words, reason)


def _partly_done(call: Subtree, reason: str) -> str | None:
    """ "I put two of the three blocks in the box, but not the red block: <why>" when a call on
    several things did some of them (None when it did all or none)."""
    each = call.each
    if each is None or not 0 < len(each.failed) < len(each.children):
        return None
    kb = call.rt.kb
    things = [t.ids[0] for t in _each_arg(each, each.children) if t.ids and t.ids[0] in kb]
    kinds = {kb[i].type for i in things}
    noun = kinds.pop() if len(kinds) == 1 else "thing"
    done = len(each.children) - len(each.failed)
    some = f"{messages.NUMBER_WORDS[done] if done < 11 else done} of the "
    some += messages.count(len(each.children), noun)
    args = list(call.task.args)
    args[each.index] = ObjectFrame(noun, text=some)
    alike = Counter(t.noun for t in _each_arg(each, each.failed))  # "the two red blocks"
    left = " and ".join(
        f"the {d}" if n == 1 else f"the {messages.count(n, d)}" for d, n in alike.items()
    )
    return messages.partly_done(
        task_words(replace(call.task, args=tuple(args), text="")), left, reason
    )


def _failed_call(node: Behaviour) -> Subtree | None:
    """The outermost call on the failed path (the one the person asked for)."""
    if isinstance(node, Subtree):
        return node
    for child in reversed(node.children):
        if child.status == Status.FAILURE:
            return _failed_call(child)
    return None


def _each_arg(each: ForEach, calls: list[Behaviour]) -> list[Ref]:
    """The thing each of these calls was made for."""
    args = [c.task.args[each.index] for c in calls if isinstance(c, Subtree)]
    return [a for a in args if isinstance(a, Ref)]


def gave_up(job: Behaviour, ticks: int) -> str:
    """Why a job still running after ``ticks`` ticks was stopped, in words."""
    return messages.gave_up(explain.activity(job), ticks, _still(job))


def _still(job: Behaviour) -> str:
    """What the job was still doing or waiting for, from its outermost loop."""
    for node in job.iterate():
        if isinstance(node, Trigger) and node is not job:
            continue
        if isinstance(node, ForDuration):
            return messages.time_not_up()
        if isinstance(node, Loop):
            if node.kind == "repeat":
                return messages.asked_to_repeat(node.times, node.runs)
            assert node.condition is not None
            words = explain.ROBOT.condition(node.condition)
            return messages.still_waiting(words, until=node.kind == "until")
    return messages.still_working()


def _facts(kb: KnowledgeBase, atoms: list[Condition], already: bool = False) -> tuple[str, int]:
    """The atoms that hold now, as one clause ("the red block and the blue block are in the bin",
    "the gripper is open and empty"): the positive ones (the negative ones say what stopped being
    true, which reads as noise), or the negative ones when there are no others ("the brakes are
    not locked"); and how many."""
    holding = list(dict.fromkeys(a for a in atoms if not atoms_hold(kb, [a])))
    shown = [a for a in holding if not a.negated] or holding
    groups: dict[tuple[str, bool, tuple[str, ...]], list[str]] = {}
    for atom in shown:
        key = (atom.predicate, atom.negated, tuple(atom.terms[1:]))
        groups.setdefault(key, []).append(atom.terms[0] if atom.terms else "")
    parts = [
        messages.fact(
            predicate,
            list(Counter(_name(kb, s) for s in subjects).items()),
            [_name(kb, t) for t in rest],
            negated,
            already,
        )
        for (predicate, negated, rest), subjects in groups.items()
    ]
    return messages.facts(parts), len(shown)
