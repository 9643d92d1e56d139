"""Safe files for everything the robot remembers: atomic writes, a cross-process lock, history.

Shared by the method store and anything else kept beside it (one directory, one lock):

* ``atomic_write`` writes a temporary file in the same directory, fsyncs it and renames it over
  the target, so a crash (even ``kill -9``) leaves the old file or the new one, never half of one;
* ``DirectoryLock`` is an advisory lock on ``<dir>/.lock`` (the ``filelock`` library: ``flock`` on
  POSIX, released by the kernel when a process dies), held around every read-merge-write so two
  processes sharing a directory never drop each other's changes;
* ``clean_stale`` removes temporary files that a killed writer left behind (only ever called with
  the lock held, so no live writer's file is touched);
* ``History`` keeps earlier versions as ``.history/<stem>.<n><suffix>``, each copied atomically,
  and only the last ``keep`` of each stem.
"""

from __future__ import annotations

import contextlib
import os
import re
import tempfile
from collections.abc import Iterator
from pathlib import Path

from filelock import FileLock, Timeout

from lingua_bt.errors import StoreError

TMP_SUFFIX = ".tmp"
LOCK_NAME = ".lock"
LOCK_TIMEOUT_S = 10.0


def atomic_write(path: Path, data: bytes) -> None:
    """Replace ``path`` by ``data`` all at once (same-directory temporary file, fsync, rename)."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=TMP_SUFFIX)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    _fsync_directory(path.parent)  # the rename itself survives a power cut


def _fsync_directory(directory: Path) -> None:
    with contextlib.suppress(OSError):  # not every platform or file system allows it
        fd = os.open(directory, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def clean_stale(directory: Path) -> list[Path]:
    """Remove the temporary files of interrupted writes; call with the directory's lock held."""
    removed = []
    for tmp in directory.glob(f".*{TMP_SUFFIX}"):
        with contextlib.suppress(OSError):
            tmp.unlink()
            removed.append(tmp)
    return removed


class DirectoryLock:
    """The cross-process lock of one directory (re-entrant within a process)."""

    def __init__(self, directory: Path, timeout: float = LOCK_TIMEOUT_S) -> None:
        self.directory = directory
        self._lock = FileLock(directory / LOCK_NAME, timeout=timeout)

    @contextlib.contextmanager
    def held(self) -> Iterator[None]:
        try:
            self._lock.acquire()
        except Timeout:
            raise StoreError(
                f"Another lingua process has held {self.directory} for over "
                f"{self._lock.timeout:.0f} s; try again when it is done."
            ) from None
        try:
            yield
        finally:
            self._lock.release()

    @contextlib.contextmanager
    def held_nowait(self) -> Iterator[None]:
        """The lock if it is free this instant; ``filelock.Timeout`` if another process has it."""
        self._lock.acquire(timeout=0)
        try:
            yield
        finally:
            self._lock.release()


class History:
    """Earlier versions of files, ``<stem>.<n><suffix>`` with ``n`` counting up per stem."""

    def __init__(self, directory: Path, keep: int) -> None:
        if keep < 1:
            raise ValueError("keep at least one earlier version")
        self.directory, self.keep = directory, keep

    def versions(self, stem: str, suffix: str) -> list[tuple[int, Path]]:
        """The kept versions of ``stem``, oldest first."""
        pattern = re.compile(re.escape(stem) + r"\.(\d+)" + re.escape(suffix))
        found = []
        if self.directory.is_dir():
            for path in self.directory.glob(f"{stem}.*{suffix}"):
                match = pattern.fullmatch(path.name)
                if match:
                    found.append((int(match.group(1)), path))
        return sorted(found)

    def add(self, path: Path) -> Path:
        """Copy ``path`` in as the newest version of its stem, then drop all but the last
        ``keep``. The copy is atomic: a crash leaves no empty or partial version."""
        self.directory.mkdir(exist_ok=True)
        versions = self.versions(path.stem, path.suffix)
        n = 1 + (versions[-1][0] if versions else 0)
        kept = self.directory / f"{path.stem}.{n}{path.suffix}"
        atomic_write(kept, path.read_bytes())
        for _, old in versions[: max(0, len(versions) + 1 - self.keep)]:
            with contextlib.suppress(OSError):
                old.unlink()
        return kept
