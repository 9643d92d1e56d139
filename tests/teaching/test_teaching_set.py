"""The held-out teaching set (``dialogues/``): each dialogue ends in the right world, and its
learned methods work again after a restart in a new situation. See ``README.md``."""

from __future__ import annotations

from pathlib import Path

import pytest
from teaching_set import dialogue_files, load, play


@pytest.mark.parametrize("path", dialogue_files(), ids=lambda p: p.stem)
def test_dialogue(path: Path, tmp_path: Path) -> None:
    outcome = play(path, tmp_path)
    assert outcome.passed, "\n".join(
        [f"{part}: {p}" for part, ps in outcome.problems.items() for p in ps] + outcome.transcript
    )


def test_the_set_is_large_enough_and_covers_three_domains() -> None:
    docs = [load(p) for p in dialogue_files()]
    assert len(docs) >= 30
    assert {d["domain"] for d in docs} == {"tabletop", "patrol", "bell"}
