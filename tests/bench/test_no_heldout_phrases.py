"""No text of ours quotes a held-out set: a tripwire against tuning on it.

The fresh held-out sentences (``benchmarks/veil/heldout_fresh.jsonl``) must never be read while
fixing the parser. A rule, test or docstring written from one of them would usually quote it, so
this test fails when any string of ``src/`` or ``tests/`` shares a run of 4 consecutive words with
a fresh held-out sentence. It reads Python string literals (``ast``) and comments (``tokenize``),
and the whole text of every other text file (data files, word lists, goldens, docs).

Words are lower-cased runs of letters and digits: punctuation and spacing do not matter.

One exemption, derived rather than chosen: a 4-word run that also occurs in a sentence of the
tuning gold set (``veil_gold.jsonl``) proves nothing, since anyone may read and quote that set
("put it in the", "fill it with water", "the bag of chips" are there). No hand-made allow-list of
common phrases is kept.

The café's frozen held-out requests (``benchmarks/cafe/heldout.jsonl``, once it is in the
repository) are guarded the same way, with the same kind of exemption: a run that also occurs in
what anyone working on the café reads (the spec's own demonstrations, and the development set,
``benchmarks/cafe/dev.jsonl``, committed before the held-out set was) proves nothing.

``PENDING`` lists runs that predate the freeze and remain in ``src/lingua_bt/`` (tolerated in the
package only). The comments and docstrings that quoted the set were reworded; what is left is a
word-list entry (see its comment in ``language/data/closed_class.yaml``). A test fails as soon as
one no longer occurs, so the list only shrinks.
This file itself is not scanned: it quotes the pending runs.
"""

from __future__ import annotations

import ast
import io
import json
import re
import tokenize
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
VEIL = REPO / "benchmarks" / "veil"
CAFE = REPO / "benchmarks" / "cafe"
ROOTS = ("src", "tests")
BINARY = {".gz", ".bin", ".png", ".ico", ".pyc"}
WORD = re.compile(r"[a-z0-9]+")
RUN = 4

PACKAGE = "src/lingua_bt/"
PENDING = {
    "look to see where",
}


# Runs of the café's phrase lists that the café held-out set happens to share. They were written
# (commit a764acc) before the held-out set came into this branch (merge 17bdf71); they are
# politeness phrases of general English that the robot must keep understanding, not quotations.
# Only tolerated in that file; a test fails once one no longer occurs there.
CAFE_PENDING = {
    ("src/lingua_bt/language/data/requests.yaml", "when you have a"),
    ("src/lingua_bt/language/data/requests.yaml", "you have a moment"),
}


def runs(text: str) -> set[str]:
    words = WORD.findall(text.lower())
    return {" ".join(words[i : i + RUN]) for i in range(len(words) - RUN + 1)}


def sentences(name: str) -> list[str]:
    lines = (VEIL / name).read_text(encoding="utf-8").splitlines()
    return [json.loads(line)["sentence"] for line in lines if line]


def cafe_requests(name: str) -> list[str]:
    """The requests of a café set (none when the file is not there)."""
    from lingua_bt.bench.cafe import load_items

    path = CAFE / name
    return [item.text for item in load_items(path)] if path.is_file() else []


def cafe_spec_demonstrations() -> list[str]:
    from lingua_bt.domains.cafe import spec as cafe_spec

    path = cafe_spec.default_path()
    if not (path / cafe_spec.FILE).is_file():
        return []
    return [d.instruction for d in cafe_spec.load(path).demonstrations]


def python_texts(source: str) -> list[str]:
    """The string literals and the comments of one Python file."""
    texts = [
        node.value
        for node in ast.walk(ast.parse(source))
        if isinstance(node, ast.Constant) and isinstance(node.value, str)
    ]
    tokens = tokenize.generate_tokens(io.StringIO(source).readline)
    texts += [tok.string for tok in tokens if tok.type == tokenize.COMMENT]
    return texts


def our_files() -> list[Path]:
    out = []
    for root in ROOTS:
        for path in sorted((REPO / root).rglob("*")):
            parts = path.relative_to(REPO).parts
            if not path.is_file() or path.suffix in BINARY or path == Path(__file__).resolve():
                continue
            if any(p == "__pycache__" or p.endswith(".egg-info") for p in parts):
                continue
            out.append(path)
    return out


def tolerated(path: str, run: str) -> bool:
    return (run in PENDING and path.startswith(PACKAGE)) or (path, run) in CAFE_PENDING


def collisions() -> set[tuple[str, str]]:
    """(file, 4-word run) for every run a file shares with a fresh held-out sentence."""
    tuning = set().union(*map(runs, sentences("veil_gold.jsonl")))
    held_out = set().union(*map(runs, sentences("heldout_fresh.jsonl"))) - tuning
    readable = set().union(*map(runs, [*cafe_requests("dev.jsonl"), *cafe_spec_demonstrations()]))
    held_out |= set().union(*map(runs, cafe_requests("heldout.jsonl"))) - readable
    found = set()
    for path in our_files():
        text = path.read_text(encoding="utf-8")
        texts = python_texts(text) if path.suffix == ".py" else [text]
        for run in set().union(*map(runs, texts)) & held_out:
            found.add((path.relative_to(REPO).as_posix(), run))
    return found


@pytest.fixture(scope="module")
def found() -> set[tuple[str, str]]:
    return collisions()


def test_no_string_of_ours_shares_four_words_with_the_fresh_held_out_set(
    found: set[tuple[str, str]],
) -> None:
    new = sorted((path, run) for path, run in found if not tolerated(path, run))
    assert not new, "reword these (they quote a held-out set):\n" + "\n".join(
        f"  {path}: '{run}'" for path, run in new
    )


def test_pending_collisions_are_still_there(found: set[tuple[str, str]]) -> None:
    stale = sorted(PENDING - {run for path, run in found if tolerated(path, run)})
    if (CAFE / "heldout.jsonl").is_file():
        stale += sorted(str(p) for p in CAFE_PENDING - found)
    assert not stale, "reworded, so delete from PENDING:\n" + "\n".join(map(str, stale))


def test_runs_ignore_case_and_punctuation() -> None:
    assert runs("Put the Cup, then -- go!") == {"put the cup then", "the cup then go"}
    assert runs("three words only") == set()
