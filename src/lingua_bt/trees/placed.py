"""What the robot placed for earlier instructions, so that a later one does not quietly undo it.

Each call that succeeds records its effects that hold ("block_1 is in the box"). An indefinite
argument ("a red block") then prefers, among the things for which its own work is not done yet,
one that no recorded effect is about: "put one red block in the box", then "put a red block in
the bin" takes another red block, not the one just boxed. When the thing a call moves is the
subject of a recorded effect that still holds (no other would do, or the person named it), the
robot says so once before it moves it ("I'm taking the red block out of the box, where I had put
it."). The record is the runtime's, and keeps only effects that still hold.
"""

from __future__ import annotations

from collections.abc import Sequence

from lingua_bt import messages
from lingua_bt.memory.method import Condition
from lingua_bt.trees.conditions import atoms_hold
from lingua_bt.trees.runtime import Runtime


def record(rt: Runtime, ids: Sequence[str], effects: Sequence[Condition]) -> None:
    """Remember the positive effects of a call that succeeded about the things it was called
    with (where it put them, not where the gripper went); forget those no longer true."""
    kept = [c for c in rt.placed if not atoms_hold(rt.kb, [c])]
    fresh = [c for c in effects if not c.negated and len(c.terms) == 2 and c.terms[0] in ids]
    rt.placed = list(dict.fromkeys([*kept, *(c for c in fresh if not atoms_hold(rt.kb, [c]))]))


def placed(rt: Runtime, thing: str) -> list[Condition]:
    """The recorded effects about ``thing`` (its subject) that still hold."""
    return [c for c in rt.placed if c.terms[0] == thing and not atoms_hold(rt.kb, [c])]


def warn_moving(
    rt: Runtime, ids: Sequence[str], effects: Sequence[Condition], kept: Sequence[Condition]
) -> None:
    """Say, once, that a call is about to move a thing the robot had placed: the call's effects
    are about the thing and are not all true yet, and neither it nor a call it runs inside puts
    the thing back (``kept``: "put the red block in the bin again" lifts it out and back)."""
    if not effects or not atoms_hold(rt.kb, effects):
        return  # nothing will change: all of it holds already
    for thing in dict.fromkeys(ids):
        if thing not in rt.kb or not any(thing in c.terms for c in effects):
            continue
        for fact in placed(rt, thing):
            if fact in kept:
                continue
            other = rt.kb[fact.terms[1]].describe() if fact.terms[1] in rt.kb else fact.terms[1]
            rt.say(messages.moving_placed(rt.kb[thing].describe(), fact.predicate, other))
            rt.placed.remove(fact)
