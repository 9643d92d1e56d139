"""The PDDL reader's answer, kept on disk: reading the repaired rules takes seconds, once.

unified-planning's PDDL reader (pyparsing) takes 2–10 s over ``domainKnowledge.pddl``, more
than everything else a home needs together. What it returns depends only on the text it is
given, so its answer (the rules as read, before the semantic fixes, which are cheap and applied
on every load) is written as JSON to the user's cache directory, named by the SHA-256 of that
text and of ``FORMAT``: another data file, another repair or another layout of the document is
another name, so a stale answer is never read. The directory is ``$LINGUA_CACHE``, else
``$XDG_CACHE_HOME/lingua-bt``, else ``~/.cache/lingua-bt``.

Writes are atomic (a temporary file in the same directory, then ``os.replace``), so two
processes loading homes at once, or a crash, never leave half a file; a file that cannot be read
or is not what it should be is ignored (and the rules read again), and a directory that cannot
be written is only logged: the cache can make loading slow again, never wrong or broken.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import tempfile
from importlib import metadata
from pathlib import Path
from typing import Any

FORMAT = 1  # the layout of the cached document; change it when the layout changes
ENV_VARIABLE = "LINGUA_CACHE"

log = logging.getLogger(__name__)


def cache_dir() -> Path:
    env = os.environ.get(ENV_VARIABLE)
    if env:
        return Path(env).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "lingua-bt"


def path_for(text: str) -> Path:
    digest = hashlib.sha256(f"{FORMAT}\n{text}".encode()).hexdigest()
    return cache_dir() / f"household-rules-{digest[:32]}.json"


def load(text: str) -> list[dict[str, Any]] | None:
    """The cached rules read from ``text`` (as ``Rule.to_dict`` documents), or None."""
    path = path_for(text)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        return None
    except (OSError, ValueError) as err:
        log.warning("ignoring the unreadable rules cache %s: %s", path, err)
        return None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        return None
    rules = doc.get("rules")
    return rules if isinstance(rules, list) else None


def save(text: str, rules: list[dict[str, Any]]) -> Path | None:
    """Keep the rules read from ``text``; the path written, or None if it could not be."""
    path = path_for(text)
    doc = {"format": FORMAT, "reader": _reader(), "rules": rules}
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                json.dump(doc, fh)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    except OSError as err:
        log.warning("could not keep the rules in %s: %s", path.parent, err)
        return None
    return path


def _reader() -> str:
    """Which reader wrote it (for a person looking at the file)."""
    try:
        return f"unified-planning {metadata.version('unified-planning')}"
    except metadata.PackageNotFoundError:
        return "unified-planning"
