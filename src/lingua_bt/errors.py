"""The project's one error family.

User and data problems (a word we do not know, an ambiguous reference, a broken method file...)
are ``LinguaError`` subclasses. They carry a ``kind`` (the JSON ``error.kind``), a message for a
person and, where it helps, a character span of the input. Programming bugs raise built-in
exceptions and are never caught by the dialogue or the interfaces.
"""

from __future__ import annotations

from typing import Any


class LinguaError(Exception):
    """Base of every error meant for the person talking to the robot."""

    kind = "Error"

    def __init__(self, message: str, span: tuple[int, int] | None = None, **details: Any) -> None:
        super().__init__(message)
        self.message = message
        self.span = span
        self.details = details

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "message": self.message,
            "span": list(self.span) if self.span else None,
        }


class UnknownWord(LinguaError):
    kind = "UnknownWord"


class Unparseable(LinguaError):
    kind = "Unparseable"


class MissingArgument(LinguaError):
    kind = "MissingArgument"


class InputTooLong(LinguaError):
    kind = "InputTooLong"


class GroundingError(LinguaError):
    """A description matched the wrong number of things in the world."""

    kind = "Grounding"


class UnknownTask(LinguaError):
    kind = "UnknownTask"


class MethodFileError(LinguaError):
    """A method file that cannot be read (reported by name; the others still load)."""

    kind = "MethodFile"


class ConfigError(LinguaError):
    """A configuration that does not validate (names the file or ``--set`` and the field)."""

    kind = "Config"


class UsageError(LinguaError):
    kind = "Usage"


class StoreError(LinguaError):
    """The method store cannot do what was asked: a bad label, a directory that is a file, a disk
    that refuses the write, a lock held too long."""

    kind = "MethodStore"
