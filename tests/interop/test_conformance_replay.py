"""Every conformance script (tests/conformance), replayed on BehaviorTree.CPP: its jobs exported
as they start, ticked by the real engine on a fresh world, ending in the same world (the state
JSON whole, the simulated time included) as the py_trees run. The scripts that do not are listed
with the reason, one of the differences docs/interop.md describes; a script that starts to
replay (or stops) must be moved, so the count in the docs stays true."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from shipped import undeclared

from lingua_bt.dialogue.script import read_script
from lingua_bt.interop.replay import replay

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "conformance"))
from conformance_spec import EXAMPLES, Spec, all_specs

LESSON = "a lesson: the lesson and its trial only run in lingua"
GROUNDING = "a description is grounded by each leaf, not once when the call starts"
STOPPED = "a job stopped or replaced by a later line runs whole on BehaviorTree.CPP"
ARRIVAL = "a trigger on an arrival is exported as the state 'at', not the robot's arrival event"

RULE = "a prohibition is checked by lingua's calls; the exported tree has no rule to check"
FEEDING = "a trigger that sets itself off is stopped by lingua's trigger; the engine's fires on"
QUESTION = "a question ('which block?') is lingua's; the exported call's leaves fail instead"
DIFFERENT = {
    "bell/lesson_do_it_again": LESSON,
    "bell/lesson_nothing_yet": LESSON,
    "bell/once_reach_bell": ARRIVAL,
    "bell/whenever_reach_bell": ARRIVAL,
    "patrol/once_get_to_passed": ARRIVAL,
    "patrol/whenever_reach_hallway": ARRIVAL,
    "patrol/whenever_reach_twice": ARRIVAL,
    "tabletop/repeat_that_a_block": GROUNDING,
    "tabletop/twice_more": GROUNDING,
    "patrol/times_endless_laps": LESSON,
    "tabletop/prohibit_before_things": RULE,
    "tabletop/prohibit_plural": RULE,
    "tabletop/partly_done": RULE,
    "tabletop/neither_answer": QUESTION,
    "tabletop/correction_everyday_words": LESSON,
    "bell/whenever_feeds_itself": FEEDING,
    "patrol/go_to_taught": LESSON,
    "patrol/keep_going_until_office": LESSON,
    "patrol/patrol_for_minutes": LESSON,
    "patrol/until_reach_hallway_patrol": LESSON,
    "tabletop/every_time_appears_put_away": LESSON,
    "tabletop/all_blocks_in_box": GROUNDING,
    "tabletop/count_in_bin": GROUNDING,
    "tabletop/fails_says_why": GROUNDING,
    "tabletop/forever_runs_out": GROUNDING,
    "tabletop/keep_until": GROUNDING,
    "tabletop/times_none_left": GROUNDING,
    "tabletop/times_three_blocks": GROUNDING,
    "tabletop/times_twice_of_three": GROUNDING,
    "tabletop/until_all_in_bin": GROUNDING,
    "tabletop/until_no_blocks": GROUNDING,
    "tabletop/until_table_empty": GROUNDING,
    "tabletop/while_blocks_on_table": GROUNDING,
    "tabletop/while_red_in_view": GROUNDING,
    "tabletop/correction_outside_lesson": STOPPED,
    "tabletop/stop_doing_task": STOPPED,
    "bell/stop_doing_task": STOPPED,
}
SPECS = all_specs()


def test_the_list_of_differences_names_real_scripts() -> None:
    assert set(DIFFERENT) <= {s.name for s in SPECS}


@pytest.mark.parametrize("spec", SPECS, ids=lambda s: s.name)
def test_a_conformance_script_replays_to_the_same_world(spec: Spec) -> None:
    methods = Path(str(EXAMPLES / spec.domain / "methods")) if spec.examples else None
    if spec.name in DIFFERENT:  # still different (lingua needs < 250 ticks a line for these)
        run = replay(spec.domain, read_script(spec.lines), methods, min(spec.max_ticks, 500))
        assert not run.same_world, f"{spec.name} now replays: take it off the list"
        assert bool(run.unexported) == (DIFFERENT[spec.name] == LESSON)
        return
    run = replay(spec.domain, read_script(spec.lines), methods, spec.max_ticks)
    assert not run.unexported and run.jobs == run.btcpp.loaded
    assert [undeclared(text) for text in run.files] == [[]] * len(run.files)  # Groot2 opens it
    assert run.same_world, "\n".join(run.differences())
    assert run.lingua_ticks == run.btcpp.ticks
