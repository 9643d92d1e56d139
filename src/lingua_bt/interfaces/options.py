"""Options of the ``lingua`` command: the parser class, numeric ranges, and the options that
several commands share (declared once, accepted after every command that takes them, with the
same meaning and range everywhere)."""

from __future__ import annotations

import argparse
from typing import Any

from lingua_bt.errors import UsageError


class CommandParser(argparse.ArgumentParser):
    """argparse, with usage errors raised as the project's own UsageError (one line)."""

    def error(self, message: str) -> None:  # type: ignore[override]
        raise UsageError(f"{message} (see '{self.prog} --help')")


def int_in(low: int, high: int | None = None):  # type: ignore[no-untyped-def]
    """An argparse type: an integer within [low, high]."""

    def convert(raw: str) -> int:
        try:
            value = int(raw)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{raw!r} is not a whole number") from None
        if value < low or (high is not None and value > high):
            span = f"between {low} and {high}" if high is not None else f"at least {low}"
            raise argparse.ArgumentTypeError(f"{value} is out of range (must be {span})")
        return value

    return convert


def rate(raw: str) -> float:
    try:
        value = float(raw)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{raw!r} is not a number") from None
    if not 0 < value <= 1000:  # also refuses nan and inf
        raise argparse.ArgumentTypeError(f"{raw} is out of range (0 < rate <= 1000 ticks/s)")
    return value


def positive_seconds(raw: str) -> float:
    """A finite, positive number of seconds."""
    try:
        value = float(raw)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{raw!r} is not a number") from None
    if not 0 < value < 1e6:  # also refuses nan and inf
        raise argparse.ArgumentTypeError(f"{raw} is out of range (0 < seconds < 1000000)")
    return value


# Options shared by several commands: each is declared once, accepted after the command (and after
# the action of ``methods``) wherever it applies, with the same meaning and range everywhere.
# Defaults are filled in after parsing (``SUPPRESS`` keeps a later parser from overwriting a value).
SHARED: dict[str, tuple[tuple[str, ...], dict[str, Any], Any]] = {
    "domain": (("--domain",), {"help": "simulated robot (default tabletop)"}, "tabletop"),
    "env": (
        ("--env",),
        {
            "metavar": "NAME|PATH",
            "help": "household home: kitchen1..10, livingRoom1..10 (VEIL-500) or an environment "
            "file (default kitchen3)",
        },
        None,
    ),
    "methods": (
        ("--methods",),
        {
            "metavar": "DIR",
            "help": "methods directory (default $LINGUA_METHODS or the user data directory)",
        },
        None,
    ),
    "show_tree": (
        ("--show-tree",),
        {"action": "store_true", "help": "print the tree after each turn"},
        False,
    ),
    "max_ticks": (
        ("--max-ticks",),
        {
            "type": int_in(1, 10_000_000),
            "metavar": "N",
            "help": "tick budget per turn, 1 to 10000000 (default 20000)",
        },
        20_000,
    ),
}


def shared(cmd: argparse.ArgumentParser, *names: str) -> argparse.ArgumentParser:
    for name in names:
        flags, kwargs, _ = SHARED[name]
        cmd.add_argument(*flags, dest=name, default=argparse.SUPPRESS, **kwargs)
    return cmd


def fill_defaults(args: argparse.Namespace) -> argparse.Namespace:
    """The shared options a command was not given, at their defaults."""
    for name, (_, _, default) in SHARED.items():
        if not hasattr(args, name):
            setattr(args, name, default)
    return args
