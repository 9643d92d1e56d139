"""Finding and loading the VEIL-500 data: which folder, which environment, cached rules.

``--env`` takes an environment's name (``kitchen3``, ``livingRoom7``: any casing) or the path of
an environment file; the rest of the data (``Objects.xml``, ``domainKnowledge.pddl``) comes from
the folder given, else from the environment file's ``..`` folder, else from ``$LINGUA_VEIL500``,
else ``../shared/data/veil500`` (from the working directory, then beside the repository). The
compiled rules are kept per file (bounded) in memory, and what the PDDL reader made of them on disk
(``rules_cache``), so only the first load on a machine waits for unified-planning's reader (2–10 s)
and loading an environment takes milliseconds.
"""

from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

from lingua_bt.domains.household.rules import Rule, load_rules
from lingua_bt.domains.household.scene import ClassInfo, load_catalog, load_scene
from lingua_bt.domains.household.world import REACH_NEARNESS, VISITED_NEARNESS, World
from lingua_bt.errors import UsageError

DEFAULT_ENV = "kitchen3"
ENV_VARIABLE = "LINGUA_VEIL500"


def default_data_dir() -> Path:
    env = os.environ.get(ENV_VARIABLE)
    if env:
        return Path(env).expanduser()
    here = Path("../shared/data/veil500")
    if here.is_dir():
        return here
    return Path(__file__).resolve().parents[5] / "shared" / "data" / "veil500"


def environment_path(env: str | None, data: Path | None = None) -> tuple[Path, Path]:
    """(environment file, data folder) for an ``--env`` value."""
    env = env or DEFAULT_ENV
    candidate = Path(env).expanduser()
    if candidate.suffix == ".xml" or candidate.is_file():
        if not candidate.is_file():
            raise UsageError(f"No environment file {candidate}.")
        folder = data or candidate.resolve().parent.parent
        if not (folder / "domainKnowledge.pddl").is_file():
            folder = default_data_dir()
        return candidate, folder
    folder = data or default_data_dir()
    environments = folder / "environments"
    if not environments.is_dir():
        raise UsageError(
            f"No VEIL-500 data at {folder} (expected environments/); "
            f"set ${ENV_VARIABLE} or give --env PATH."
        )
    known = {p.stem.lower(): p for p in environments.glob("*.xml")}
    path = known.get(env.lower().removesuffix(".xml"))
    if path is None:
        names = ", ".join(sorted(p.stem for p in known.values()))
        raise UsageError(f"Unknown environment {env!r} (known: {names}).")
    return path, folder


def _stamp(path: Path) -> tuple[str, float, int]:
    try:
        stat = path.stat()
    except OSError as err:
        raise UsageError(f"can't read {path}: {err.strerror or err}") from None
    return (str(path.resolve()), stat.st_mtime, stat.st_size)


@lru_cache(maxsize=4)
def _rules(stamp: tuple[str, float, int], skip: tuple[str, ...]) -> dict[str, Rule]:
    return load_rules(Path(stamp[0]), skip)


@lru_cache(maxsize=4)
def _catalog(stamp: tuple[str, float, int]) -> dict[str, ClassInfo]:
    return load_catalog(Path(stamp[0]))


def rules_of(folder: Path, skip: tuple[str, ...] = ()) -> dict[str, Rule]:
    """The fixed rules of the folder's PDDL file (but the fixes named in ``skip``)."""
    return _rules(_stamp(folder / "domainKnowledge.pddl"), skip)


def catalog_of(folder: Path) -> dict[str, ClassInfo]:
    return _catalog(_stamp(folder / "Objects.xml"))


def load_world(
    env: str | None = None, data: Path | None = None, nearness: str = REACH_NEARNESS
) -> World:
    """A fresh simulated home; ``nearness`` is the robot's (``World``), "visited" as the corpus's
    own simulator had it (moving to a place never ends being near the places before)."""
    path, folder = environment_path(env, data)
    skip = ("moveto-leaves",) if nearness == VISITED_NEARNESS else ()
    return World(load_scene(path), catalog_of(folder), rules_of(folder, skip), nearness=nearness)
