"""The lexicon's data file: named columns of strings or small integers, decoded on demand.

Loading is the cost that counts (every ``lingua parse`` pays it), so nothing is decoded until
it is used: a column of numbers becomes an ``array`` with one copy, a column of strings is cut
into blocks of ``BLOCK`` entries and a block is split into Python strings the first time one
of its entries is read.  A parse touches a few dozen blocks of the ~1,900, so a command-line
run neither builds a hash table of 150,000 lemmas nor creates their strings.  A sorted column
is searched by bisection, first over the first entry of each block, then within one block.
The generator (``tools/gen_lexicon.py``) writes the file with :func:`encode`; the loader
(``wordnet.py``) reads it with :class:`Columns`.

Layout (``FORMAT`` 1), byte for byte the same for the same columns::

    b"lingua-bt lexicon\\n"   magic line
    u32 little-endian         length of the header
    header                    JSON: {"format": 1, "block": BLOCK, "columns": {name: {...}}}
    payload                   the columns, each starting at a multiple of 8

Each column is ``{"kind", "offset", "size", "count"}`` (``offset`` from the start of the
payload, ``size`` in bytes, ``count`` entries) and a text column also has ``block_ends``, the
byte offset where each block's last entry ends.  ``kind`` is ``text`` (ASCII strings joined by
``\\n``; a string may not contain one) or ``u8``/``u16``/``u32`` (little-endian unsigned).
"""

from __future__ import annotations

import json
import sys
from array import array
from bisect import bisect_left, bisect_right
from collections.abc import Iterator, Mapping, Sequence
from typing import Any, overload

FORMAT = 1
MAGIC = b"lingua-bt lexicon\n"
BLOCK = 128  # strings per block: a parse's first look-ups each split one block (~10 µs)
_TYPECODES = {"u8": "B", "u16": "H", "u32": "I" if array("I").itemsize == 4 else "L"}
_LIMITS = {"u8": 0xFF, "u16": 0xFFFF, "u32": 0xFFFF_FFFF}
_ALIGN = 8

Column = Sequence[str] | tuple[str, Sequence[int]]  # strings, or (integer kind, values)


class DataFileError(ValueError):
    """The data file is not a lexicon of this format (a packaging fault, not a user's)."""


def encode(columns: Mapping[str, Column]) -> bytes:
    """The file holding ``columns``: each a sequence of strings, or ``(kind, integers)``."""
    header: dict[str, dict[str, Any]] = {}
    payload = bytearray()
    for name, column in columns.items():
        entry: dict[str, Any]
        if isinstance(column, tuple):
            kind, values = column
            if any(v < 0 or v > _LIMITS[kind] for v in values):
                raise ValueError(f"column {name}: a value does not fit {kind}")
            data = array(_TYPECODES[kind], values)
            if sys.byteorder == "big":
                data.byteswap()
            blob = data.tobytes()
            entry = {"kind": kind, "count": len(values)}
        else:
            if any("\n" in s or not s.isascii() for s in column):
                raise ValueError(f"column {name}: a string is not ASCII or contains a newline")
            blocks = ["\n".join(column[i : i + BLOCK]) for i in range(0, len(column), BLOCK)]
            blob = "\n".join(blocks).encode("ascii")
            ends, at = [], -1
            for joined in blocks:  # a block ends where the separator before the next one is
                at += 1 + len(joined)
                ends.append(at)
            entry = {"kind": "text", "count": len(column), "block_ends": ends}
        payload += b"\0" * (-len(payload) % _ALIGN)
        header[name] = {**entry, "offset": len(payload), "size": len(blob)}
        payload += blob
    head = {"format": FORMAT, "block": BLOCK, "columns": header}
    encoded = json.dumps(head, sort_keys=True, separators=(",", ":")).encode("ascii")
    return MAGIC + len(encoded).to_bytes(4, "little") + encoded + bytes(payload)


class Strings(Sequence[str]):
    """A column of strings, split into Python strings one block at a time, on first use."""

    def __init__(self, raw: bytes, offset: int, count: int, ends: list[int], block: int) -> None:
        """The column of ``count`` strings at ``offset`` in ``raw``, its blocks ending at
        ``ends`` (relative to ``offset``)."""
        self._raw, self._count, self._block = raw, count, block
        self._starts = [offset + end + 1 for end in (-1, *ends)][: len(ends)]
        self._ends = [offset + end for end in ends]
        self._blocks: list[list[str] | None] = [None] * len(ends)

    def _decoded(self, b: int) -> list[str]:
        """Block ``b`` as strings (split once, then kept: at most the whole column)."""
        strings = self._blocks[b]
        if strings is None:
            text = self._raw[self._starts[b] : self._ends[b]].decode("ascii")
            strings = self._blocks[b] = text.split("\n")
        return strings

    def __len__(self) -> int:
        return self._count

    @overload
    def __getitem__(self, row: int) -> str: ...
    @overload
    def __getitem__(self, row: slice) -> list[str]: ...
    def __getitem__(self, row: int | slice) -> str | list[str]:
        if isinstance(row, slice):
            return [self[i] for i in range(*row.indices(self._count))]
        if not -self._count <= row < self._count:
            raise IndexError(row)
        b, i = divmod(row % self._count, self._block)
        return self._decoded(b)[i]

    def __iter__(self) -> Iterator[str]:
        for b in range(len(self._ends)):
            yield from self._decoded(b)


class SortedStrings(Strings):
    """A sorted column of strings, searched by bisection: nothing to build at load time."""

    def __init__(self, raw: bytes, offset: int, count: int, ends: list[int], block: int) -> None:
        super().__init__(raw, offset, count, ends, block)
        # the first string of each block (the whole block when it holds one string)
        self._firsts = [
            raw[start : end if (cut := raw.find(b"\n", start, end)) < 0 else cut].decode("ascii")
            for start, end in zip(self._starts, self._ends, strict=True)
        ]

    def row(self, word: str) -> int | None:
        """The position of ``word``, or None when the column does not have it."""
        b = bisect_right(self._firsts, word) - 1
        if b < 0:
            return None
        strings = self._decoded(b)
        i = bisect_left(strings, word)
        return b * self._block + i if i < len(strings) and strings[i] == word else None

    def __contains__(self, word: object) -> bool:
        return isinstance(word, str) and self.row(word) is not None


class Columns:
    """The columns of a data file, each decoded when asked for."""

    def __init__(self, raw: bytes) -> None:
        if not raw.startswith(MAGIC):
            raise DataFileError("not a lingua-bt lexicon file")
        start = len(MAGIC) + 4
        size = int.from_bytes(raw[len(MAGIC) : start], "little")
        header = json.loads(raw[start : start + size])
        if header.get("format") != FORMAT:
            raise DataFileError(f"lexicon format {header.get('format')}, expected {FORMAT}")
        self._block: int = header["block"]
        self._columns: dict[str, dict[str, Any]] = header["columns"]
        self._raw, self._payload = raw, start + size

    def names(self) -> list[str]:
        """The names of the columns, sorted."""
        return sorted(self._columns)

    def _column(self, name: str, kinds: tuple[str, ...]) -> tuple[dict[str, Any], int]:
        """A column's header entry and where it starts in the file."""
        entry = self._columns.get(name)
        if entry is None:
            raise DataFileError(f"the lexicon has no column {name!r}")
        if entry["kind"] not in kinds:
            raise DataFileError(f"column {name!r} is {entry['kind']}, not {' or '.join(kinds)}")
        return entry, self._payload + entry["offset"]

    def text(self, name: str) -> Strings:
        """A column of strings."""
        entry, at = self._column(name, ("text",))
        return Strings(self._raw, at, entry["count"], entry["block_ends"], self._block)

    def sorted_text(self, name: str) -> SortedStrings:
        """A column of strings the generator sorted, to search (see :class:`SortedStrings`)."""
        entry, at = self._column(name, ("text",))
        return SortedStrings(self._raw, at, entry["count"], entry["block_ends"], self._block)

    def ints(self, name: str) -> array[int]:
        """A column of integers."""
        entry, at = self._column(name, tuple(_TYPECODES))
        values = array(_TYPECODES[entry["kind"]])
        values.frombytes(self._raw[at : at + entry["size"]])
        if sys.byteorder == "big":
            values.byteswap()
        return values
