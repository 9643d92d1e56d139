"""Carrying out a skill tick by tick: its controller instructions, each taking simulated time.

Moving takes the distance on the ground plane divided by the robot's speed (the robot is drawn
on its way); every other instruction takes ``STEP_SECONDS``. An instruction's effects happen when
its time is up; an instruction the rules refuse fails the skill with the reason in words ("I'm not
near the fridge"), and an interrupted skill simply stops where it is.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from py_trees.common import Status

from lingua_bt.domains.household.rules import ROBOT
from lingua_bt.domains.household.skills import Instruction, Skill
from lingua_bt.domains.household.states import state_names
from lingua_bt.domains.household.world import Outcome, World
from lingua_bt.trees.actions import Action

if TYPE_CHECKING:
    from lingua_bt.domains.household.domain import Household

STEP_SECONDS = 1.0


class SkillAction(Action):
    def __init__(self, domain: Household, skill: Skill, args: Sequence[str]) -> None:
        self.primitive = skill.method.label
        super().__init__(args)
        self.domain, self.skill = domain, skill
        self.queue: list[Instruction] = []
        self.until = 0.0
        self.origin = (0.0, 0.0, 0.0)

    @property
    def world(self) -> World:
        return self.domain.world

    def fail(self, why: str) -> Status:
        self.domain.failures.append(f"{self.name}: {why}")  # what went wrong, for reports
        return super().fail(why)

    def start(self) -> None:
        planned = self.skill.recipe(self.world, self.domain.relations, self.args)
        self.problem = planned if isinstance(planned, str) else ""
        self.queue = [] if isinstance(planned, str) else list(planned)
        self._begin()

    def _begin(self) -> None:
        now = self.domain.clock.now()
        if not self.queue:
            return
        verb, names = self.queue[0]
        seconds = STEP_SECONDS
        if verb == "moveto" and names:
            target = self.world.resolve(names[0])
            if target is not None:
                seconds = max(STEP_SECONDS, self.world.travel_seconds(target))
                self.origin = self.world.robot_position
                self.goal = self.world.place_of(target)
        self.started, self.until = now, now + seconds

    def step(self) -> Status:
        if self.problem:
            return self.fail(self.problem)
        if not self.queue:
            return Status.SUCCESS
        now = self.domain.clock.now()
        verb, names = self.queue[0]
        if now < self.until - 1e-9:
            if verb == "moveto":  # on the way: drawn where it is
                f = (now - self.started) / max(1e-9, self.until - self.started)
                self.world.robot_position = tuple(  # type: ignore[assignment]
                    o + (g - o) * f for o, g in zip(self.origin, self.goal, strict=True)
                )
            return Status.RUNNING
        outcome = self.world.run(verb, list(names))
        self.domain.sync()
        if not outcome.ok:
            return self.fail(outcome.why or because(self.world, outcome, self.domain))
        idle = nothing_happened(self.world, outcome, self.domain)
        if idle is not None:
            return self.fail(idle)
        self.queue.pop(0)
        if not self.queue:
            return Status.SUCCESS
        self._begin()
        return Status.RUNNING


def nothing_happened(world: World, outcome: Outcome, domain: Household) -> str | None:
    """Why a rule whose effects are all conditional changed nothing ("the coke is empty."), or
    None when it changed something (or was done already): pouring from an empty can runs, but
    none of its ``when`` effects fires, and that is not done."""
    rule = world.rules.get(outcome.rule)
    if rule is None or outcome.already or outcome.added or outcome.deleted:
        return None
    if not rule.effects or not all(e.conditions for e in rule.effects):
        return None
    conditions = [c for e in rule.effects for c in e.conditions]
    contents = set(state_names().contents)
    subjects = {c.terms[0] for c in conditions}
    if len(subjects) == 1 and all(
        c.predicate == "state" and not c.negated and state_names().canonical(c.terms[1]) in contents
        for c in conditions
    ):  # every effect needs the thing to hold some content: it holds none
        term = next(iter(subjects))
        oid = outcome.binding.get(term, world.resolve(term) or term)
        return f"the {domain.describe(oid)} is empty."
    unmet = rule.effects[0].conditions
    return because(world, Outcome(False, rule.name, unmet=unmet, binding=outcome.binding), domain)


def because(world: World, outcome: Outcome, domain: Household) -> str:
    """Why a rule refused, in words: "I'm not near the fridge"."""
    if not outcome.unmet:
        return "that didn't work."
    parts = []
    for lit in outcome.unmet:
        terms = [outcome.binding.get(t, world.resolve(t) or t) for t in lit.terms]
        thing = [domain.describe(t) for t in terms]
        if lit.predicate == "Near":
            parts.append(f"I'm {'' if lit.negated else 'not '}near the {thing[-1]}")
        elif lit.predicate == "Grasping":
            parts.append(f"I'm {'already' if lit.negated else 'not'} holding the {thing[-1]}")
        elif lit.predicate.startswith("Is"):
            parts.append(f"the {thing[0]} is not {lit.predicate[2:].lower()}")
        elif lit.predicate == "state":
            spec = state_names().flags.get(state_names().canonical(lit.terms[1]))
            word = spec.relation.replace("_", " ") if spec else f"full of {lit.terms[1].lower()}"
            if spec is not None and spec.part is not None:
                part = (
                    world.resolve(world.objects[terms[0]].name + spec.part)
                    if terms[0] in world.objects
                    else None
                )
                thing[0] = domain.describe(part) if part else thing[0]
            parts.append(f"the {thing[0]} is {'' if lit.negated else 'not '}{word}")
        else:
            parts.append(f"{'not ' if not lit.negated else ''}{lit}")
    return "; ".join(parts) + "."


__all__ = ["ROBOT", "SkillAction", "because"]
