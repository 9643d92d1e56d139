"""The held-out teaching set (``dialogues/``): each dialogue ends in the right world, and its
learned methods work again after a restart in a new situation. See ``README.md``."""

from __future__ import annotations

from pathlib import Path

import pytest
from teaching_set import dialogue_files, load, play

# Dialogues of the frozen set that still fail, each with why (never edited to pass: fix the robot).
KNOWN_FAILURES: dict[str, str] = {}


def marked(path: Path) -> object:
    why = KNOWN_FAILURES.get(path.stem)
    return (
        path
        if why is None
        else pytest.param(path, marks=pytest.mark.xfail(reason=why, strict=True))
    )


@pytest.mark.parametrize("path", [marked(p) for p in dialogue_files()], ids=lambda p: p.stem)
def test_dialogue(path: Path, tmp_path: Path) -> None:
    outcome = play(path, tmp_path)
    assert outcome.passed, "\n".join(
        [f"{part}: {p}" for part, ps in outcome.problems.items() for p in ps] + outcome.transcript
    )


def test_the_set_is_large_enough_and_covers_three_domains() -> None:
    docs = [load(p) for p in dialogue_files()]
    assert len(docs) >= 30
    assert {d["domain"] for d in docs} == {"tabletop", "patrol", "bell"}
