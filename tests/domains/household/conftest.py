"""Fixtures for the household domain: the VEIL-500 data beside the repository, fresh homes."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from lingua_bt.dialogue.session import Session
from lingua_bt.domains.household import Household
from lingua_bt.domains.household.loader import default_data_dir

DATA = default_data_dir()
pytestmark = pytest.mark.skipif(
    not (DATA / "domainKnowledge.pddl").is_file(),
    reason="the VEIL-500 data (../shared/data/veil500) is not beside the repo",
)


@pytest.fixture
def data() -> Path:
    if not (DATA / "domainKnowledge.pddl").is_file():
        pytest.skip("the VEIL-500 data (../shared/data/veil500) is not beside the repo")
    return DATA


@pytest.fixture
def kitchen(data: Path) -> Household:
    return Household("kitchen3", data)


@pytest.fixture
def living(data: Path) -> Household:
    return Household("livingRoom7", data)


Talk = Callable[[str], list[str]]


@pytest.fixture
def talker() -> Callable[[Household], tuple[Session, Talk]]:
    return _talker


def _talker(domain: Household) -> tuple[Session, Talk]:
    """A session with the domain, and a function that says one line and returns the replies."""
    session = Session(domain)

    def say(text: str) -> list[str]:
        start = len(session.transcript)
        session.hear(text)
        session.run_until_idle(3000)
        return session.said_since(start)

    return session, say
