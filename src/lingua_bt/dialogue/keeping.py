"""Keeping what the robot was taught: saved when the disk allows, held in memory until it does.

A lesson is written to the method store as soon as it is learned. When the disk refuses (full,
read-only, gone) the method stays known in memory, the robot says so, and the ``Keeper`` holds it
as *unsaved*: every later save tries it again, ``@save`` retries at once and ``@save DIR`` writes
everything the robot knows to another directory. Nothing taught is lost while the process lives,
and interfaces warn before it ends with lessons still unsaved.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterable
from typing import Any

from lingua_bt import messages
from lingua_bt.errors import StoreError, UsageError
from lingua_bt.memory.method import Method
from lingua_bt.memory.store import MethodStore

log = logging.getLogger(__name__)
Key = tuple[str, tuple[str, ...]]  # (label, parameter types): one overload


def key_of(method: Method) -> Key:
    return method.label, tuple(p.type for p in method.params)


class Keeper:
    """The lessons of one session that are not on disk yet."""

    def __init__(self, store: MethodStore | None, say: Callable[[str], None]) -> None:
        self.store, self.say = store, say
        self.unsaved: dict[Key, Method] = {}

    def keep(self, method: Method) -> None:
        """Save a newly learned method (and any earlier one the disk refused)."""
        if self.store is not None:
            self.unsaved[key_of(method)] = method
            self.retry(method.words or method.label)

    def drop(self, methods: Iterable[Method]) -> None:
        """Forgotten: no longer to be saved."""
        for method in methods:
            self.unsaved.pop(key_of(method), None)

    def retry(self, words: str | None = None) -> str | None:
        """Write every unsaved lesson; None when all are saved, else why not (and said so:
        about ``words`` when a lesson just ended, else about all that wait)."""
        assert self.store is not None
        for key, method in list(self.unsaved.items()):
            try:
                self.store.add(method)
            except StoreError as err:
                log.warning("could not save %s: %s", method.label, err.message)
                if words is not None:
                    self.say(messages.not_saved(words, err.message))
                else:
                    self.say(messages.still_unsaved(len(self.unsaved), err.message))
                return err.message
            del self.unsaved[key]
        return None

    def directive(self, methods: Callable[[], Iterable[Method]]) -> Any:
        """The ``@save [DIR]`` handler: retry, or write every composite method to DIR."""

        def save(args: list[str], options: dict[str, Any]) -> str | None:
            if len(args) > 1:
                raise UsageError("Usage: @save [DIR]")
            if not args:
                if self.store is None:
                    raise UsageError("@save: this session has no methods directory; try @save DIR.")
                count = len(self.unsaved)
                if self.retry() is not None:
                    return None
                return messages.saved(count, str(self.store.directory))
            target = MethodStore(args[0])
            composite = [m for m in methods() if m.primitive is None]
            labels = sorted({m.label for m in composite})
            try:
                for label in labels:
                    target.save(label, [m for m in composite if m.label == label])
            except StoreError as err:
                raise UsageError(f"@save: {err.message}") from None
            return messages.saved(len(labels), str(target.directory))

        return save
