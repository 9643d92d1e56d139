"""The primitives' declared conditions against the rules that carry them out.

The planner reads the skills' STRIPS summary; the World runs the PDDL rules. A ground action whose
declared preconditions hold must run, and leave its declared effects true: checked for every
ground action applicable in a home after a few moves that make many of them applicable.
"""

from __future__ import annotations

import pytest

from lingua_bt.domains.household import Household
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.planning.problem import instantiate, kb_holds

SETUPS = {
    "kitchen3": ["moveto Kettle", "grasp Kettle", "moveto Mug_1", "grasp Mug_1", "moveto Sink"],
    "livingRoom7": ["moveto Cd_1", "grasp Cd_1", "moveto Xbox_1", "grasp Xbox_1", "moveto Tv_1"],
}


@pytest.mark.parametrize("env", sorted(SETUPS))
def test_applicable_actions_run_and_achieve_what_they_declare(data, env: str) -> None:  # type: ignore[no-untyped-def]
    probe = Household(env, data)
    for step in SETUPS[env]:
        assert probe.world.run(step.split()[0], step.split()[1:]).ok, step
    saved = probe.world.snapshot()
    registry = MethodRegistry(probe.skill_list()[i].method for i in range(len(probe.skill_list())))
    actions = instantiate(registry, probe.kb)
    holds = kb_holds(probe.kb)
    checked = 0
    for action in actions:
        probe.world.restore(saved)
        if not (all(holds(f) for f in action.pre) and not any(holds(f) for f in action.pre_not)):
            continue
        node = probe.action(action.step.label, list(action.step.args))
        node.setup()
        for _ in range(400):
            node.tick_once()
            probe.step()
            if node.status.name in ("SUCCESS", "FAILURE"):
                break
        assert node.status.name == "SUCCESS", f"{action}: {node.feedback_message}"
        missing = [f for f in action.add if not holds(f)] + [f for f in action.delete if holds(f)]
        assert not missing, f"{action} left {missing}"
        checked += 1
    assert checked >= 10


def test_grounding_stays_small_with_the_guards(kitchen: Household) -> None:
    registry = MethodRegistry(kitchen.primitives())
    guarded = instantiate(registry, kitchen.kb)
    unguarded = instantiate(registry, kitchen.kb, prune_static=False)
    assert len(guarded) < 2000 < len(unguarded)
