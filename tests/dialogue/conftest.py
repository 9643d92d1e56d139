"""Shared helpers of the dialogue tests: sessions over the simulated tabletop, and a talk helper."""

from __future__ import annotations

import shutil
from importlib import resources
from pathlib import Path

import pytest

from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop

EXAMPLES = resources.files("lingua_bt") / "examples" / "tabletop"


def talk(session: Session, *utterances: str, max_ticks: int = 5000) -> list[str]:
    """Say each utterance, run until idle, and return what the robot said meanwhile."""
    start = len(session.transcript)
    for text in utterances:
        if text.startswith("@"):
            session.domain.directive(text)
        else:
            session.hear(text)
        session.run_until_idle(max_ticks)
    return session.said_since(start)


def questions(lines: list[str]) -> list[str]:
    return [line for line in lines if line.endswith("?")]


@pytest.fixture
def empty_session(tmp_path: Path) -> Session:
    """A tabletop robot that knows only its primitives, with a methods directory."""
    return Session.open(Tabletop(), tmp_path / "methods")


@pytest.fixture
def example_session(tmp_path: Path) -> Session:
    """A tabletop robot with the shipped pick_up and put_in methods."""
    methods = tmp_path / "methods"
    shutil.copytree(str(EXAMPLES / "methods"), methods)
    return Session.open(Tabletop(), methods)
