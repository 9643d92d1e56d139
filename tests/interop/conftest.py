"""Methods taught by the shipped dialogues, learned once per test session."""

from __future__ import annotations

from pathlib import Path

import pytest
from shipped import turns

from lingua_bt.dialogue.script import run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import make_domain


def taught(directory: Path, domain: str, script: str) -> Path:
    session = Session.open(make_domain(domain), directory)
    for _ in run_script(session, turns(domain, script)):
        pass
    return directory


@pytest.fixture(scope="session")
def sorting_methods(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """pick_up, put_in and put_away as teach_sort.txt teaches them."""
    return taught(tmp_path_factory.mktemp("sorting"), "tabletop", "teach_sort.txt")


@pytest.fixture(scope="session")
def patrol_methods(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """patrol (and nothing else) as patrol.txt teaches it."""
    return taught(tmp_path_factory.mktemp("patrol"), "patrol", "patrol.txt")


@pytest.fixture(scope="session")
def go_to_methods(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return taught(tmp_path_factory.mktemp("go_to"), "patrol", "go_to.txt")
