"""The method store: methods as human-readable, versioned YAML files, one file per label.

Writes are atomic (temporary file in the same directory, then ``os.replace``) so a crash never
leaves half a method behind, and nothing taught is ever lost: the version a new lesson replaces, or
a method the person tells the robot to forget, is kept in ``.history/``. Loading reports each
unreadable file by name and still loads the others.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from lingua_bt.errors import MethodFileError
from lingua_bt.memory.method import FORMAT, Method

SUFFIX = ".yaml"
HISTORY = ".history"  # earlier versions of re-taught and forgotten methods (never loaded)


def default_methods_dir() -> Path:
    """``$LINGUA_METHODS``, else the user's data directory."""
    env = os.environ.get("LINGUA_METHODS")
    if env:
        return Path(env).expanduser()
    base = os.environ.get("XDG_DATA_HOME") or Path.home() / ".local" / "share"
    return Path(base) / "lingua-bt" / "methods"


@dataclass
class LoadReport:
    methods: list[Method] = field(default_factory=list)
    errors: list[MethodFileError] = field(default_factory=list)


class MethodStore:
    """A directory of method files."""

    def __init__(self, directory: Path | str) -> None:
        self.directory = Path(directory)

    def path(self, label: str) -> Path:
        return self.directory / f"{label}{SUFFIX}"

    def load(self) -> LoadReport:
        report = LoadReport()
        if not self.directory.is_dir():
            return report
        for path in sorted(self.directory.glob(f"*{SUFFIX}")):
            try:
                report.methods.extend(read_file(path))
            except MethodFileError as err:
                report.errors.append(err)
        return report

    def save(self, label: str, methods: list[Method]) -> Path:
        """Write every overload of one label, atomically."""
        doc = {"format": FORMAT, "label": label, "methods": [m.to_dict() for m in methods]}
        text = yaml.safe_dump(doc, sort_keys=False, allow_unicode=True, width=100)
        return self.write(f"{label}{SUFFIX}", text)

    def write(self, name: str, text: str) -> Path:
        """Write one file of the directory atomically, keeping the version it replaces."""
        self.directory.mkdir(parents=True, exist_ok=True)
        target = self.directory / name
        if target.exists() and target.read_text(encoding="utf-8") != text:
            self.keep(target)  # re-taught: the earlier version stays in the history
        fd, tmp = tempfile.mkstemp(dir=self.directory, prefix=f".{target.stem}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(text)
                fh.flush()
                os.fsync(fh.fileno())
            os.replace(tmp, target)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        return target

    def forget(self, label: str) -> bool:
        """Remove a label's file; it moves to the history, so it can still be restored by hand."""
        path = self.path(label)
        if path.exists():
            self.keep(path)
            path.unlink()
            return True
        return False

    @property
    def history(self) -> Path:
        return self.directory / HISTORY

    def keep(self, path: Path) -> Path:
        """Copy a method file into the history as ``<label>.<n>.yaml`` (n counts up)."""
        self.history.mkdir(exist_ok=True)
        n = 1 + max(
            (
                int(p.suffixes[-2][1:])
                for p in self.history.glob(f"{path.stem}.*{SUFFIX}")
                if len(p.suffixes) >= 2 and p.suffixes[-2][1:].isdigit()
            ),
            default=0,
        )
        kept = self.history / f"{path.stem}.{n}{SUFFIX}"
        shutil.copy2(path, kept)
        return kept

    def labels(self) -> list[str]:
        if not self.directory.is_dir():
            return []
        return sorted(p.stem for p in self.directory.glob(f"*{SUFFIX}"))


def read_file(path: Path) -> list[Method]:
    """The methods of one file, or a MethodFileError naming the file and what is wrong."""
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" near line {mark.line + 1}" if mark is not None else ""
        raise MethodFileError(
            f"I can't read the method file {path.name}: it is not valid YAML{where}; "
            "I left it alone and loaded the others.",
            path=str(path),
        ) from None
    except (OSError, UnicodeDecodeError) as err:
        raise MethodFileError(
            f"I can't read the method file {path.name}: {_first_line(err)}", path=str(path)
        ) from None
    if not isinstance(doc, dict) or "methods" not in doc:
        raise MethodFileError(f"The method file {path.name} has no 'methods' list.", path=str(path))
    if doc.get("format", FORMAT) > FORMAT:
        raise MethodFileError(
            f"The method file {path.name} is format {doc['format']}; "
            f"I only know formats up to {FORMAT}.",
            path=str(path),
        )
    try:
        return [Method.from_dict(m) for m in doc["methods"]]
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as err:
        raise MethodFileError(
            f"The method file {path.name} is broken: {_first_line(err)}", path=str(path)
        ) from None


def _first_line(err: BaseException) -> str:
    return (str(err).strip().splitlines() or [type(err).__name__])[0]
