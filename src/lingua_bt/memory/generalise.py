"""Generalisation: from one taught example to a re-usable method.

A lesson is a task as the person said it ("put the block in the bin"), the objects its arguments
grounded to when the lesson began, and the steps the person gave. ``generalise`` turns it into a
``Method`` whose parameters are the task's arguments:

* a step object becomes a parameter when it *is* an argument: a pronoun resolved to it (or, in a
  lesson, an unresolved "it", whose topic is the first argument), the same description ("the
  block" for "the red block", never "the blue block"), or a description that grounds to exactly the
  same, non-empty set of objects. Two descriptions that both fail to ground are therefore never
  taken for one another (the original system compared empty groundings and confused them);
* every other object stays a constant description, grounded afresh each time ("the bin");
* a parameter's type is the grounded object's type, except for a named fixture (the bin, whose id
  is its type's name: the only one of its kind) whose type says nothing more than "that one", so it
  generalises to its parent type: "put the block in the bin" gives
  ``put_in(x: block, y: container)``.

``infer_effects`` and ``infer_preconditions`` fill in what the planner needs: effects are what
changed in the world during the demonstration, restricted to facts about the arguments and lifted
to ``?params``; preconditions are the preconditions of the leading steps that no earlier step
establishes, and the facts about the arguments that the demonstration used up. Everything here is
pure: it reads the knowledge base and the registry, never writes.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import replace

from lingua_bt import frames as f
from lingua_bt.memory.method import Condition, Method, Parameter
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.world.grounding import ground, noun_matches
from lingua_bt.world.kb import Fact, KnowledgeBase

PARAM_NAMES = ("x", "y", "z", "w")
# Frames whose sub-frames only run when a condition says so (effects seen under them are not
# unconditional effects of the method).
CONDITIONAL = (f.If, f.Selector, f.When, f.While, f.Until)


def param_name(index: int) -> str:
    return PARAM_NAMES[index] if index < len(PARAM_NAMES) else f"p{index + 1}"


def parameter_type(kb: KnowledgeBase, thing_id: str) -> str:
    """The type a parameter bound to ``thing_id`` during the lesson should accept."""
    thing = kb.get(thing_id)
    if thing is None:
        return "thing"
    chain = kb.types.ancestors(thing.type)
    if thing.id == thing.type and len(chain) > 2:  # a named fixture: generalise to its kind
        return chain[1]
    return thing.type


def generalise(
    task: f.Task,
    arg_ids: Sequence[tuple[str, ...]],
    steps: Sequence[f.Frame],
    kb: KnowledgeBase,
    label: str | None = None,
) -> Method:
    """The method taught by ``steps`` for ``task`` (argument i grounded to ``arg_ids[i]``)."""
    params = tuple(
        Parameter(param_name(i), parameter_type(kb, ids[0]) if ids else "thing")
        for i, ids in enumerate(arg_ids)
    )
    # a parameter is named by the noun the person used, or by its object's type when the argument
    # was settled by a question ("the blue one" names one block; the method is about blocks)
    nouns = [
        kb[a.ids[0]].type if isinstance(a, f.Ref) and a.ids and a.ids[0] in kb else _noun(a)
        for a in task.args
    ]
    slots = [
        _Slot(a, tuple(ids), f.Param(p.name, nouns[i]))
        for i, (a, ids, p) in enumerate(zip(task.args, arg_ids, params, strict=True))
    ]
    body_steps = tuple(lift_step(s, slots, kb) for s in steps)
    body = body_steps[0] if len(body_steps) == 1 else f.Sequence(body_steps)
    words = task.text or task.name.replace("_", " ")
    return Method(
        label or task.name,
        params,
        body=body,
        learned=True,
        words=words,
        doc=f"Learned from the person: {words}.",
    )


class _Slot:
    """One argument of the taught task: its description, what it grounded to, its parameter."""

    def __init__(self, frame: f.Frame, ids: tuple[str, ...], param: f.Param) -> None:
        self.frame, self.ids, self.param = frame, ids, param


def _noun(frame: f.Frame) -> str:
    if isinstance(frame, f.ObjectFrame):
        return frame.noun
    if isinstance(frame, f.Anaphora) and frame.resolved is not None:
        return _noun(frame.resolved)
    if isinstance(frame, (f.Ref, f.Param)):
        return frame.noun
    return ""


def lift_step(step: f.Frame, slots: Sequence[_Slot], kb: KnowledgeBase) -> f.Frame:
    """One step with the task's arguments replaced by parameters (and words regenerated later)."""

    def lift(frame: f.Frame) -> f.Frame:
        if isinstance(frame, f.Anaphora):
            if frame.resolved is None:  # in a lesson "it" is the lesson's topic: the first argument
                return slots[0].param if slots else frame
            return frame.resolved  # already lifted bottom-up: a Param or a constant description
        if isinstance(frame, (f.ObjectFrame, f.Ref)):
            slot = _matching_slot(frame, slots, kb)
            return slot.param if slot is not None else frame
        if isinstance(frame, f.Task) and any(isinstance(a, f.Param) for a in frame.args):
            # The person's words name the example ("put it in the bin"); when bound to other
            # objects the robot must describe what it actually does, so the words are regenerated.
            return replace(frame, text="")
        return frame

    return f.map_frames(step, lift)


def _matching_slot(frame: f.Frame, slots: Sequence[_Slot], kb: KnowledgeBase) -> _Slot | None:
    for slot in slots:
        if frame == slot.frame or _same_description(frame, slot.frame):
            return slot
    if isinstance(frame, f.Ref):
        return next((s for s in slots if s.ids and set(frame.ids) == set(s.ids)), None)
    if not isinstance(frame, f.ObjectFrame) or any(
        r for r in frame.relations if _mentions_param(r.object)
    ):
        return None
    found = ground(frame, kb)
    if not found.ok or not found.chosen:  # nothing to compare: never confuse two failures
        return None
    return next((s for s in slots if s.ids and set(found.chosen) == set(s.ids)), None)


def _mentions_param(frame: f.Frame) -> bool:
    return any(isinstance(x, f.Param) for x in f.walk(frame))


def _same_description(a: f.Frame, b: f.Frame) -> bool:
    """ "the block" refers back to "the red block": same noun, no adjective the argument lacks."""
    if isinstance(b, f.Anaphora) and b.resolved is not None:
        b = b.resolved
    if not (isinstance(a, f.ObjectFrame) and isinstance(b, f.ObjectFrame)):
        return False
    if a.noun != b.noun or a.determiner in ("a", "an", "another", "every", "all"):
        return False
    return set(a.adjectives) <= set(b.adjectives) and (
        not a.relations or a.relations == b.relations
    )


# --- effects and preconditions ------------------------------------------------------------------
def lift_atom(
    fact: Fact | Condition, ids_to_params: dict[str, str], negated: bool = False
) -> Condition:
    terms = fact.terms if isinstance(fact, Condition) else fact[1:]
    predicate = fact.predicate if isinstance(fact, Condition) else fact[0]
    neg = fact.negated if isinstance(fact, Condition) else negated
    return Condition(
        predicate, tuple("?" + ids_to_params[t] if t in ids_to_params else t for t in terms), neg
    )


def infer_effects(
    before: Iterable[Fact],
    after: Iterable[Fact],
    binding: dict[str, str],
    body: f.Frame,
    kb: KnowledgeBase,
) -> tuple[Condition, ...]:
    """What the demonstration changed about the arguments, lifted to parameters.

    A change involving a constant that the body only mentions under a condition ("if it is blue put
    it in the box") is one branch's outcome, not an effect of the method. Then the other changes
    cannot be trusted to mean "done" either (after "pick it up" the block is off the table, but not
    yet put away, and a Subtree skips a method whose effects hold), so such a method gets no
    effects at all: its outcome depends on the branch taken.
    """
    ids_to_params = {thing: name for name, thing in binding.items()}
    old, new = set(before), set(after)
    changes = [(fact, False) for fact in sorted(new - old)]
    changes += [(fact, True) for fact in sorted(old - new)]
    only_conditional = conditional_nouns(body)
    out: list[Condition] = []
    for fact, negated in changes:
        terms = fact[1:]
        if not any(t in ids_to_params for t in terms):
            continue
        constants = [t for t in terms if t not in ids_to_params]
        if any(_described_by(kb, t, only_conditional) for t in constants):
            return ()
        out.append(lift_atom(fact, ids_to_params, negated))
    return tuple(out)


def conditional_nouns(body: f.Frame) -> set[str]:
    """Nouns the body mentions only inside conditional parts."""
    everywhere = {x.noun for x in f.walk(body) if isinstance(x, f.ObjectFrame)}
    return everywhere - _unconditional_nouns(body)


def _unconditional_nouns(frame: f.Frame) -> set[str]:
    if isinstance(frame, CONDITIONAL):
        return set()
    if isinstance(frame, f.ObjectFrame):
        return {frame.noun} | {n for r in frame.relations for n in _unconditional_nouns(r.object)}
    out: set[str] = set()
    for child in _children(frame):
        out |= _unconditional_nouns(child)
    return out


def _children(frame: f.Frame) -> list[f.Frame]:
    if isinstance(frame, f.Sequence):
        return list(frame.children)
    if isinstance(frame, (f.Repeat, f.ForDuration)):
        return [frame.body]
    if isinstance(frame, (f.Task, f.Statement)):
        return list(frame.args)
    if isinstance(frame, f.Anaphora) and frame.resolved is not None:
        return [frame.resolved]
    return []


def _described_by(kb: KnowledgeBase, thing_id: str, nouns: set[str]) -> bool:
    thing = kb.get(thing_id)
    return thing is not None and any(noun_matches(n, thing, kb.types) for n in nouns)


def leading_tasks(body: f.Frame) -> list[f.Task]:
    """The tasks the body certainly starts with, in order, up to its first conditional step."""
    out: list[f.Task] = []
    for step in body.children if isinstance(body, f.Sequence) else (body,):
        if isinstance(step, f.Sequence):
            inner = leading_tasks(step)
            out.extend(inner)
            if len(inner) != len(step.children):
                break
        elif isinstance(step, f.Task) and not step.negated:
            out.append(step)
        else:
            break
    return out


def infer_preconditions(
    bound_body: f.Frame, binding: dict[str, str], registry: MethodRegistry, kb: KnowledgeBase
) -> tuple[Condition, ...]:
    """Preconditions of the leading steps that no earlier step establishes, lifted to parameters.

    ``bound_body`` is the generalised body with parameters bound (as it ran in the try), so each
    step's method is looked up with real argument types, as the Subtree did.
    """
    ids_to_params = {thing: name for name, thing in binding.items()}
    established: set[Condition] = set()
    needed: list[Condition] = []
    for task in leading_tasks(bound_body):
        groundings = [ground(a, kb) for a in task.args]
        if not all(g.ok and g.chosen for g in groundings):
            break
        ids = [g.chosen[0] for g in groundings]
        method = _lookup(registry, task.name, ids, kb)
        if method is None:
            break
        step_binding = {p.name: i for p, i in zip(method.params, ids, strict=True)}
        for pre in (c.bind(step_binding) for c in method.preconditions):
            if pre not in established and pre not in needed:
                needed.append(pre)
        established |= {c.bind(step_binding) for c in method.effects}
    return tuple(lift_atom(c, ids_to_params) for c in needed)


def consumed_facts(effects: Iterable[Condition]) -> tuple[Condition, ...]:
    """Facts about the arguments that the demonstration used up (true before, false after), as
    preconditions: a method that ends ``not holding(gripper, ?x)`` needs the block held to begin
    with, so the planner knows to pick it up first (STRIPS: what an action deletes, it requires)."""
    return tuple(Condition(e.predicate, e.terms) for e in effects if e.negated)


def _lookup(
    registry: MethodRegistry, label: str, ids: list[str], kb: KnowledgeBase
) -> Method | None:
    types = [kb[i].type for i in ids]
    found = registry.lookup(label, types, kb.types)
    if found is not None:
        return found
    extended = [
        lb
        for lb in registry.labels()
        if lb.startswith(label + "_") and lb.count("_") == label.count("_") + 1
    ]
    return registry.lookup(extended[0], types, kb.types) if len(extended) == 1 else None
