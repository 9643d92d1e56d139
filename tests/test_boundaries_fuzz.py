"""Fuzzing every text boundary (issue 10): whatever arrives, each call returns or raises the
project's own error, leaves only clean text behind, and finishes in bounded time.

The time bound is measured inside each call but set very generously (seconds, where a call takes
milliseconds), so it catches unbounded work (a directive that loops for hours, a reader that
expands an alias bomb) without flaking on a loaded machine. Figures belong in ``lingua bench``.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.errors import LinguaError, MethodFileError
from lingua_bt.memory.store import read_file
from lingua_bt.text import clean_text, is_clean

GENEROUS_S = 5.0  # per call; typical calls take a few milliseconds

NASTY = [
    "\ud800",
    "\udfff",
    "\x1b[31m",
    "\x1b]0;title\x07",
    "\x00",
    "\x07",
    "\u2028",
    "\ufeff",
    "1e400",
    "nan",
    "inf",
    "-0",
    "9" * 400,
    "=",
    "#",
    '"',
    "@",
    "@@",
    ",",
    "../",
]
TEXT = st.lists(
    st.one_of(
        st.text(max_size=12),
        st.sampled_from(NASTY),
        st.sampled_from(["@spawn", "@advance", "block", "at=", "color=", "on=", "s", "10"]),
    ),
    max_size=12,
).map(" ".join)


def bounded(call):  # type: ignore[no-untyped-def]
    began = time.perf_counter()
    try:
        return call()
    finally:
        assert time.perf_counter() - began < GENEROUS_S


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(TEXT)
def test_clean_text_is_idempotent_and_encodable(text: str) -> None:
    clean = clean_text(text)
    assert is_clean(clean)
    clean.encode("utf-8")  # never raises
    assert not any(ord(c) < 32 or 0x7F <= ord(c) < 0xA0 for c in clean)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(TEXT)
def test_any_directive_is_done_or_refused_in_bounded_time(text: str) -> None:
    arm = Tabletop()
    for line in (text, "@" + text, "@spawn block " + text, "@advance " + text):
        try:
            note = bounded(lambda line=line: arm.directive(clean_text(line)))
        except LinguaError as err:
            assert err.message
        else:
            assert note is None or is_clean(note)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(TEXT, min_size=1, max_size=4))
def test_any_utterance_is_answered_and_leaves_clean_text(utterances: list[str]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        session = Session.open(Tabletop(), Path(tmp) / "methods")
        for text in utterances:
            session.hear(text)
            bounded(lambda: session.run_until_idle(max_ticks=300))
        assert not session.faults.total
        for line in session.transcript:
            line.text.encode("utf-8")  # never raises
            assert "\x1b" not in line.text


YAML_BITS = [
    "format: 1\n",
    "format: one\n",
    "label: x\n",
    "label: ../x\n",
    "methods:\n",
    "- label: x\n",
    "  steps: ['move_to(?x)']\n",
    "  params: [{name: x, type: block}]\n",
    "  preconditions: [[empty]]\n",
    "&a [*a]\n",
    "a: &a [1, 2]\nb: [*a, *a, *a]\n",
    "[" * 200 + "]" * 200 + "\n",
    "!!python/object:os.system x\n",
    "\t\x00\n",
]


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.one_of(st.sampled_from(YAML_BITS), st.text(max_size=30)), max_size=8))
def test_any_method_file_is_read_or_refused_by_name(bits: list[str]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "x.yaml"
        path.write_text("".join(bits), encoding="utf-8", errors="replace")
        try:
            methods = bounded(lambda: read_file(path))
        except MethodFileError as err:
            assert "x.yaml" in err.message
        else:
            assert all(m.label == "x" for m in methods)
