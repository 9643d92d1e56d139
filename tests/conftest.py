"""Shared fixtures: a tabletop world with the shipped example methods, ready to tick."""

from __future__ import annotations

import os
import shutil
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.memory.store import MethodStore
from lingua_bt.trees.root import LinguaRoot
from lingua_bt.trees.runtime import Runtime

REPO = Path(__file__).resolve().parents[1]
EXAMPLE_METHODS = REPO / "src" / "lingua_bt" / "examples" / "tabletop" / "methods"


def pytest_configure(config: pytest.Config) -> None:
    """What the household's PDDL reader made of the rules is kept in pytest's own cache folder
    (``.pytest_cache``), not the user's: read once, then every later run and process reuses it."""
    cache = getattr(config, "cache", None)
    if cache is not None and "LINGUA_CACHE" not in os.environ:
        os.environ["LINGUA_CACHE"] = str(cache.mkdir("lingua-cache"))


@dataclass
class Rig:
    """A domain, its runtime and a Lingua root, ticked by hand in tests."""

    domain: Tabletop
    runtime: Runtime
    root: LinguaRoot
    said: list[str] = field(default_factory=list)
    finished: list[tuple[str, str]] = field(default_factory=list)

    def tick(self, n: int = 1) -> None:
        for _ in range(n):
            self.root.tick_once()
            self.domain.step()

    def run(self, limit: int = 5000) -> int:
        for used in range(1, limit + 1):
            self.tick()
            if self.root.idle:
                return used
        raise AssertionError(f"still busy after {limit} ticks")


@pytest.fixture
def methods_dir(tmp_path: Path) -> Path:
    target = tmp_path / "methods"
    shutil.copytree(EXAMPLE_METHODS, target)
    return target


@pytest.fixture
def rig(methods_dir: Path) -> Rig:
    domain = Tabletop()
    registry = MethodRegistry(domain.primitives())
    report = MethodStore(methods_dir).load()
    assert not report.errors
    for method in report.methods:
        registry.add(method)
    said: list[str] = []
    runtime = Runtime(domain.kb, registry, domain.clock, domain.action, say=said.append)
    rig = Rig(domain, runtime, LinguaRoot(), said)
    rig.root.on_finish = lambda job, status: rig.finished.append((job.name, status.name))
    rig.root.setup(runtime=runtime)
    return rig
