"""The simulated robots, by name."""

from __future__ import annotations

from lingua_bt.domains.base import Domain
from lingua_bt.domains.bell import Bell
from lingua_bt.domains.household import Household
from lingua_bt.domains.patrol import Patrol
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.errors import UsageError

DOMAINS: dict[str, type[Domain]] = {
    "tabletop": Tabletop,
    "patrol": Patrol,
    "bell": Bell,
    "household": Household,
}


def make_domain(name: str, env: str | None = None) -> Domain:
    """A fresh robot of a domain; ``env`` picks the household's home (a name or a file)."""
    if name not in DOMAINS:
        known = ", ".join(sorted(DOMAINS))
        raise UsageError(f"Unknown domain {name!r} (known: {known}).")
    if name == "household":
        return Household(env=env)
    if env is not None:
        raise UsageError(f"--env is for the household domain, not {name}.")
    return DOMAINS[name]()
