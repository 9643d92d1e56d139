"""Finding and loading the VEIL-500 data: which folder, which environment, cached rules.

``--env`` takes an environment's name (``kitchen3``, ``livingRoom7``: any casing) or the path of
an environment file; the rest of the data (``Objects.xml``, ``domainKnowledge.pddl``) comes from
the folder given, else from the environment file's ``..`` folder, else from ``$LINGUA_VEIL500``,
else ``../shared/data/veil500`` (from the working directory, then beside the repository). The
compiled rules are cached per file (bounded), so a session or a benchmark worker parses the PDDL
once (unified-planning's reader takes a second or more) and loading an environment takes
milliseconds.
"""

from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

from lingua_bt.domains.household.rules import Rule, load_rules
from lingua_bt.domains.household.scene import ClassInfo, load_catalog, load_scene
from lingua_bt.domains.household.world import World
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
def _rules(stamp: tuple[str, float, int]) -> dict[str, Rule]:
    return load_rules(Path(stamp[0]))


@lru_cache(maxsize=4)
def _catalog(stamp: tuple[str, float, int]) -> dict[str, ClassInfo]:
    return load_catalog(Path(stamp[0]))


def rules_of(folder: Path) -> dict[str, Rule]:
    return _rules(_stamp(folder / "domainKnowledge.pddl"))


def catalog_of(folder: Path) -> dict[str, ClassInfo]:
    return _catalog(_stamp(folder / "Objects.xml"))


def load_world(env: str | None = None, data: Path | None = None) -> World:
    """A fresh simulated home."""
    path, folder = environment_path(env, data)
    return World(load_scene(path), catalog_of(folder), rules_of(folder))
