"""Gapping: a verbless clause of phrases repeats the task before it.

"place it near the wall and near the counter", "put the mug on the shelf or on the desk": the
grammar's ``gap`` rule (after "and"/"or" only) gives a TaskD with ``gap`` set and only its
phrases; the sequence it is in fills the verb, particles and objects from the item before it. A gap
with nothing to repeat keeps ``gap`` set and the builder penalises the reading.
"""

from __future__ import annotations

import copy
from typing import Any

from lingua_bt.language.semantics.drafts import NP, Control, NPList, Seq, TaskD


def ungap(gap: Any, before: Any) -> Any:
    """Fill a gapped clause with the verb, particles and objects of the task before it.

    The objects are copied without the phrases the grammar gave them greedily (attachment takes
    them out of the noun phrases again and would count the first task's place as the second's;
    only "of" stays, it belongs to its noun). The gap may sit under a post (a condition, a
    duration) of its own; it is the innermost body then.
    """
    target = gap
    while isinstance(target, Control):
        target = target.body
    while isinstance(target, Seq) and target.items:
        target = target.items[-1]
    source = before
    while isinstance(source, Control) or (isinstance(source, Seq) and source.items):
        source = source.body if isinstance(source, Control) else source.items[-1]
    if not (isinstance(target, TaskD) and target.gap):
        return gap
    if isinstance(source, TaskD) and source.verb:
        target.verb = source.verb
        target.particles = list(source.particles)
        if not target.objs:  # "... and the blue one in the box" names its own object
            target.objs = [_without_phrases(o) for o in copy.deepcopy(source.objs)]
        first = target.pps[0].prep if target.pps else ""
        if first in target.particles:
            # "turn on the tv and on the radio": the gap repeats the particle with its object,
            # read like the first clause (particle and object)
            target.objs = [target.pps.pop(0).np]
        target.using = source.using
        target.negated = source.negated
        target.gap = False
    return gap


def _without_phrases(obj: Any) -> Any:
    """``obj`` (a copy) without its trailing phrases other than "of" ("the cup of tea")."""
    last = obj.items[-1] if isinstance(obj, NPList) else obj
    while isinstance(last, NP):
        last.pps = [pp for pp in last.pps if pp.prep == "of"][:1]
        if not last.pps or not isinstance(last.pps[0].np, NP):
            break
        last = last.pps[0].np
    return obj
