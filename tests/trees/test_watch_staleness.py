"""A kept condition is never stale: in every domain, through every way its robot changes the world.

Conditions are kept while the knowledge base's version stays the same (``trees.conditions.Watch``).
Here real robots run real instructions (moving, grasping, releasing, spawning, driving, naming
places, braking, ringing, time passing with nothing else changing) and after every tick and every
directive each kept condition must equal a fresh evaluation of the same frame.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import make_domain
from lingua_bt.trees.conditions import Outcome, Watch, evaluate
from lingua_bt.world.kb import KnowledgeBase, Thing, TypeHierarchy


def the(noun: str, *adjectives: str, det: str = "the") -> f.ObjectFrame:
    return f.ObjectFrame(noun, adjectives, det, text=" ".join([det, *adjectives, noun]))


def on(subject: f.Frame, preposition: str, obj: f.Frame) -> f.Assertion:
    return f.Assertion(subject, {"preposition": preposition, "object": obj})


def is_(subject: f.Frame, adjective: str, event: bool = False) -> f.Assertion:
    return f.Assertion(subject, {"adjective": adjective}, event=event)


CONDITIONS = {
    "tabletop": [
        on(the("block", "red"), "in", the("bin")),
        on(the("block", det="a"), "on", the("table")),
        f.Task("see", "see", None, (the("block", "red", det="a"),)),
        is_(the("gripper"), "open"),
        is_(the("gripper"), "empty"),
        is_(the("table"), "empty"),
        is_(the("block", det="a"), "appearing", event=True),
        f.Not(on(the("block", det="any"), "in", the("box"))),
    ],
    "patrol": [
        on(f.Agent(), "at", the("kitchen")),
        on(f.Agent(), "at", the("hallway")),
        f.Task("reach", "reach", None, (the("hallway"),)),
        is_(the("kitchen"), "reachable"),
    ],
    "bell": [
        is_(the("bell"), "ringing"),  # volatile: it stops after three seconds by itself
        is_(the("bell"), "rung"),
        is_(the("brakes"), "locked"),
        on(f.Agent(), "at", the("bell")),
        f.Task("hear", "hear", None, (the("bell"),)),
    ],
}

SCRIPTS = {
    "tabletop": [
        "@spawn block color=red on=table",
        "@spawn block color=blue on=table",
        "put the red block in the bin",
        "put the blue block in the box",
        "@spawn block color=green on=table",
        "pick up the green block",
        "put it in the bin",
    ],
    "patrol": [
        "this is the kitchen",
        "@place robot 6 6",
        "this is the hallway",
        "drive to the kitchen",
        "drive to the hallway",
    ],
    "bell": [
        "ring the bell",
        "@advance 5s",
        "lock the brakes",
        "@unlock brakes",
        "ring the bell",
        "@advance 2s",
        "@advance 2s",
    ],
}


class Checker:
    """Keeps a Watch per condition (from the start and from event 0) and compares it with a
    fresh evaluation after each step."""

    def __init__(self, session: Session, conditions: list[f.Frame]) -> None:
        self.session = session
        self.watches = [(Watch(c), since) for c in conditions for since in (None, 0)]
        self.last: dict[int, Outcome] = {}
        self.kept = 0  # how often a watch answered from memory (so caching really happened)

    def check(self) -> None:
        kb = self.session.domain.kb
        for n, (watch, since) in enumerate(self.watches):
            got = watch.outcome(kb, since)
            assert got == evaluate(watch.frame, kb, since), (watch.frame, kb.version)
            self.kept += got is self.last.get(n)
            self.last[n] = got

    def play(self, line: str, max_ticks: int = 3000) -> None:
        if line.startswith("@"):
            self.session.domain.directive(line)
            self.check()
        else:
            self.session.hear(line)
        for _ in range(max_ticks):
            self.session.tick()
            self.check()
            if self.session.quiet:
                return
        raise AssertionError(f"{line!r} still busy after {max_ticks} ticks")


@pytest.mark.parametrize("domain", list(SCRIPTS))
def test_kept_conditions_follow_the_world(domain: str, methods_dir: Path) -> None:
    session = Session.open(make_domain(domain), methods_dir if domain == "tabletop" else None)
    checker = Checker(session, CONDITIONS[domain])
    checker.check()
    for line in SCRIPTS[domain]:
        checker.play(line)
    said = [line.text for line in session.transcript if line.speaker == "R"]
    assert said and not [s for s in said if s.startswith("I couldn't") or "?" in s], said
    assert checker.kept > 0  # the world stood still sometimes, and the watches knew it


def test_a_volatile_relation_is_asked_again_although_nothing_changed() -> None:
    session = Session(make_domain("bell"))
    checker = Checker(session, [is_(the("bell"), "ringing")])
    checker.play("@unlock brakes")
    checker.play("ring the bell")
    watch, _ = checker.watches[0]
    kb = session.domain.kb
    assert watch.outcome(kb).holds
    version = kb.version
    session.domain.directive("@advance 5s")  # time passes, nothing in the world changes
    assert kb.version == version
    assert not watch.outcome(kb).holds


# --- any sequence of changes, on a small world with a pure geometric relation ---------------------
CHANGES = st.lists(
    st.tuples(
        st.sampled_from(
            ["into", "out", "paint", "flag", "add", "remove", "tell", "untell", "event"]
        ),
        st.integers(1, 4),
        st.sampled_from(["red", "blue"]),
    ),
    max_size=25,
)


def small_world() -> KnowledgeBase:
    kb = KnowledgeBase(TypeHierarchy({"object": "thing", "block": "object", "place": "thing"}))
    kb.add(Thing("bin", "place", position=(5.0, 0.0, 0.0)))
    kb.register_relation(
        "in",
        lambda kb, a, b: b == "bin" and abs(kb[a].position[0] - 5.0) < 0.5,
        pure=True,
    )
    kb.events.declare("appearing")
    for n in (1, 2):
        kb.add(Thing(f"block_{n}", "block", {"color": "red"}))
    return kb


def change(kb: KnowledgeBase, action: str, n: int, colour: str) -> None:
    block = kb.get(f"block_{n}")
    if action == "add":
        kb.add(Thing(f"block_{n}", "block", {"color": colour}))
    elif block is None:
        return
    elif action == "into":
        block.position = (5.0, 0.0, 0.0)
    elif action == "out":
        block.position = (0.0, 0.0, 0.0)
    elif action == "paint":
        block.attributes["color"] = colour
    elif action == "flag":
        block.attributes["wet"] = not block.attributes.get("wet", False)
    elif action == "remove":
        kb.remove(block.id)
    elif action == "tell":
        kb.assert_fact("broken", block.id)
    elif action == "untell":
        kb.retract_fact("broken", block.id)
    elif action == "event":
        kb.events.record("appearing", block.id)


@settings(max_examples=100, deadline=None)
@given(CHANGES)
def test_a_kept_condition_equals_a_fresh_one_after_any_changes(
    changes: list[tuple[str, int, str]],
) -> None:
    kb = small_world()
    red, any_block = the("block", "red", det="a"), the("block", det="any")
    frames = [
        on(red, "in", the("bin")),
        on(f.ObjectFrame("block", determiner="all"), "in", the("bin")),
        is_(the("block", "wet", det="a"), "broken"),
        f.Not(is_(any_block, "wet")),
        is_(red, "appearing", event=True),
        is_(the("bin"), "empty"),
    ]
    watches = [(Watch(frame), since) for frame in frames for since in (None, 0)]
    for step in [None, *changes]:
        if step is not None:
            change(kb, *step)
        for watch, since in watches:
            assert watch.outcome(kb, since) == evaluate(watch.frame, kb, since)
