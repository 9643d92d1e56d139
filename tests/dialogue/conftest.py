"""Fixtures of the dialogue tests: sessions over the simulated tabletop."""

from __future__ import annotations

import shutil
from importlib import resources
from pathlib import Path

import pytest

from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop

EXAMPLES = resources.files("lingua_bt") / "examples" / "tabletop"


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
