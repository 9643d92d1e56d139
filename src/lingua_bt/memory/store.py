"""The method store: methods as human-readable, versioned YAML files, one file per label.

Nothing taught is ever lost, and no file can stop the robot:

* writes are atomic and happen under a cross-process lock (``memory.files``); a lesson is
  *merged* into the file as it is on disk at that moment (``add``/``remove`` re-read, change one
  overload and write back), so two processes teaching the same label keep both overloads;
* the version a new lesson replaces, or a method the person tells the robot to forget, is copied
  into ``.history/`` (the last ``keep`` per label; ``$LINGUA_HISTORY_KEEP`` or 20);
* temporary files left by a killed writer are removed when the store is loaded;
* every file is checked against the schema (``memory.schema``) with size, depth and alias limits;
  a broken file is reported by name and field and the others still load;
* a label becomes a path only after it is checked (letters, digits, ``_`` and ``-``), so no label
  can name a file outside the directory;
* methods that call themselves, directly or through others, are refused at load, naming the ring.

Failures to write (a full or read-only disk) raise ``StoreError`` with one plain sentence; the
caller keeps the lesson in memory (see ``Session.learned``).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import yaml
from filelock import Timeout

from lingua_bt.errors import MethodFileError, StoreError
from lingua_bt.memory.files import DirectoryLock, History, atomic_write, clean_stale
from lingua_bt.memory.method import FORMAT, Method
from lingua_bt.memory.recursion import Cycle, find_cycles
from lingua_bt.memory.schema import (
    Dumper,
    FileProblem,
    LimitExceeded,
    check_meaning,
    load_yaml,
    structure,
    valid_label,
)

SUFFIX = ".yaml"
HISTORY = ".history"  # earlier versions of re-taught and forgotten methods (never loaded)
DEFAULT_KEEP = 20
MAX_FILE_BYTES = 256 * 1024  # a learned method is a few kilobytes


def default_methods_dir() -> Path:
    """``$LINGUA_METHODS``, else the user's data directory."""
    env = os.environ.get("LINGUA_METHODS")
    if env:
        return Path(env).expanduser()
    base = os.environ.get("XDG_DATA_HOME") or Path.home() / ".local" / "share"
    return Path(base) / "lingua-bt" / "methods"


def default_keep() -> int:
    """How many earlier versions of each label the history keeps: ``$LINGUA_HISTORY_KEEP``."""
    raw = os.environ.get("LINGUA_HISTORY_KEEP", "")
    if raw.strip().isdigit() and int(raw) >= 1:
        return int(raw)
    return DEFAULT_KEEP


@dataclass
class LoadReport:
    methods: list[Method] = field(default_factory=list)
    errors: list[MethodFileError] = field(default_factory=list)


def dump(label: str, methods: list[Method]) -> str:
    """The text of a method file."""
    doc = {"format": FORMAT, "label": label, "methods": [m.to_dict() for m in methods]}
    return yaml.dump(doc, Dumper=Dumper, sort_keys=False, allow_unicode=True, width=100)


class MethodStore:
    """A directory of method files."""

    def __init__(self, directory: Path | str, keep: int | None = None) -> None:
        self.directory = Path(directory)
        self.keep = keep if keep is not None else default_keep()
        self.lock = DirectoryLock(self.directory)
        self.history = History(self.directory / HISTORY, self.keep)

    def path(self, label: str) -> Path:
        """The file of ``label``; refuses any label that is not a plain method name."""
        if not valid_label(label):
            raise StoreError(
                f"{label!r} is not a method name (letters, digits, _ and -, starting with a "
                "letter; no paths)."
            )
        return self.directory / f"{label}{SUFFIX}"

    def check_directory(self) -> None:
        if self.directory.exists() and not self.directory.is_dir():
            raise StoreError(
                f"The methods directory {self.directory} is a file, not a directory "
                "(give --methods a directory)."
            )

    # --- reading ------------------------------------------------------------------------------
    def load(self, primitives: Iterable[Method] | None = None) -> LoadReport:
        """Every method in the directory; broken and recursive files are reported and skipped.

        ``primitives`` (the domain's) tell the recursion check which calls end in an action; the
        check needs them (a call of ``grasp`` is a recursion only where no primitive takes it),
        so without them (``None``) it is left to whoever knows the domain."""
        self.check_directory()
        report = LoadReport()
        if not self.directory.is_dir():
            return report
        self._clean_stale()
        by_file: dict[str, list[Method]] = {}
        for path in sorted(self.directory.glob(f"*{SUFFIX}")):
            try:
                by_file[path.name] = read_file(path)
            except MethodFileError as err:
                report.errors.append(err)
        methods = [m for group in by_file.values() for m in group]
        cycles = find_cycles([*methods, *primitives]) if primitives is not None else []
        for cycle in cycles:
            names = [f"{label}{SUFFIX}" for label in cycle.labels]
            for name in names:
                by_file.pop(name, None)
            report.errors.append(recursion_error(cycle, names, self.directory))
        report.methods = [m for group in by_file.values() for m in group]
        return report

    def labels(self) -> list[str]:
        if not self.directory.is_dir():
            return []
        return sorted(p.stem for p in self.directory.glob(f"*{SUFFIX}") if valid_label(p.stem))

    # --- writing ------------------------------------------------------------------------------
    def save(self, label: str, methods: list[Method]) -> Path:
        """Write every overload of one label (replacing what the file held), atomically."""
        return self.update(label, lambda _current: list(methods))

    def add(self, method: Method) -> Path:
        """Merge one overload into its label's file as it is on disk now (replacing the overload
        with the same parameter types, keeping every other)."""
        types = _types(method)
        return self.update(
            method.label, lambda current: [*(m for m in current if _types(m) != types), method]
        )

    def remove(self, label: str, methods: Iterable[Method]) -> None:
        """Take the overloads with these parameter types out of a label's file; when none is
        left the file is forgotten (moved to the history)."""
        gone = {_types(m) for m in methods}
        self.update(label, lambda current: [m for m in current if _types(m) not in gone])

    def forget(self, label: str) -> bool:
        """Remove a label's file; it moves to the history, so it can still be restored by hand."""
        path = self.path(label)
        with self._writing(path):
            if not path.exists():
                return False
            self.history.add(path)
            path.unlink()
            return True

    def update(self, label: str, change: Callable[[list[Method]], list[Method]]) -> Path:
        """Re-read ``label``'s file, apply ``change`` to its overloads and write the result
        (or forget the label when nothing is left), all under the directory's lock."""
        path = self.path(label)
        with self._writing(path):
            current: list[Method] = []
            if path.exists():
                try:
                    current = read_file(path)
                except MethodFileError:
                    current = []  # unreadable: kept in the history as it was, then replaced
            methods = change(current)
            if not methods:
                if path.exists():
                    self.history.add(path)
                    path.unlink()
                return path
            text = dump(label, methods).encode("utf-8")
            if path.exists():
                if path.read_bytes() == text:
                    return path
                self.history.add(path)  # re-taught: the earlier version stays in the history
            atomic_write(path, text)
            return path

    @contextlib.contextmanager
    def _writing(self, path: Path) -> Iterator[None]:
        """The directory made and locked; a disk that refuses becomes one ``StoreError``."""
        self.check_directory()
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            with self.lock.held():
                yield
        except OSError as err:
            reason = err.strerror or type(err).__name__
            raise StoreError(
                f"I couldn't write {path.name} in {self.directory}: {reason}.",
                errno=err.errno,
            ) from None

    def _clean_stale(self) -> None:
        """Remove temporary files of interrupted writes, if no writer holds the lock now (a
        store with none is only read: loading never creates a file)."""
        leftovers = [*self.directory.glob(".*.tmp"), *self.history.directory.glob(".*.tmp")]
        if not leftovers:
            return
        # a read-only store is still readable; a busy one is cleaned next time
        with contextlib.suppress(OSError, Timeout), self.lock.held_nowait():
            clean_stale(self.directory)
            if self.history.directory.is_dir():
                clean_stale(self.history.directory)


def _types(method: Method) -> tuple[str, ...]:
    return tuple(p.type for p in method.params)


def recursion_error(cycle: Cycle, files: list[str], directory: Path) -> MethodFileError:
    return MethodFileError(
        f"I left out {', '.join(files)}: {cycle}, so it would never finish. "
        "Teach it again with steps that end.",
        path=str(directory / files[0]),
    )


def read_file(path: Path) -> list[Method]:
    """The methods of one file, or a MethodFileError naming the file and what is wrong."""
    name = path.name
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise MethodFileError(
                f"The method file {name} is {size:,} bytes; a method file is at most "
                f"{MAX_FILE_BYTES:,}.",
                path=str(path),
            )
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise MethodFileError(
            f"I can't read the method file {name}: {_first_line(err)}", path=str(path)
        ) from None
    try:
        doc = load_yaml(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" near line {mark.line + 1}" if mark is not None else ""
        raise MethodFileError(
            f"I can't read the method file {name}: it is not valid YAML{where}.", path=str(path)
        ) from None
    except LimitExceeded as err:
        raise MethodFileError(
            f"I can't read the method file {name}: {err}.", path=str(path)
        ) from None
    try:
        dicts = check_meaning(structure(doc), path.stem)
        return [Method.from_dict(d) for d in dicts]
    except FileProblem as problem:
        at = f" at {problem.where}" if problem.where else ""
        raise MethodFileError(
            f"The method file {name} is broken{at}: {problem.what.rstrip('.')}.", path=str(path)
        ) from None
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as err:
        raise MethodFileError(
            f"The method file {name} is broken: {_first_line(err)}", path=str(path)
        ) from None


def _first_line(err: BaseException) -> str:
    return (str(err).strip().splitlines() or [type(err).__name__])[0]
