"""The simulated robots, by name."""

from __future__ import annotations

from lingua_bt.domains.base import Domain
from lingua_bt.domains.bell import Bell
from lingua_bt.domains.cafe import Cafe
from lingua_bt.domains.patrol import Patrol
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.errors import UsageError

DOMAINS: dict[str, type[Domain]] = {
    "tabletop": Tabletop,
    "patrol": Patrol,
    "bell": Bell,
    "cafe": Cafe,
}


def make_domain(name: str) -> Domain:
    try:
        return DOMAINS[name]()
    except KeyError:
        known = ", ".join(sorted(DOMAINS))
        raise UsageError(f"Unknown domain {name!r} (known: {known}).") from None
