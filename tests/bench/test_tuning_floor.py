"""The tuning gold's exact match never falls below its recorded figure (a ratchet, not a timer).

The figure lives in ``benchmarks/veil/tuning_floor.json``; ``lingua bench veil`` prints the
current one. Scoring is the benchmark's own (every item counts, "not a command" included). Only
the tuning set is recomputed here (340 sentences): the held-out sets are measured by the
benchmark, never used as a test that a fix could be shaped to pass.
"""

from __future__ import annotations

import json
from pathlib import Path

from lingua_bt.bench.veil import score_set
from lingua_bt.bench.veil_gold import TUNING

VEIL = Path(__file__).resolve().parents[2] / "benchmarks" / "veil"


def test_tuning_gold_exact_match_does_not_fall_below_its_record() -> None:
    floor = json.loads((VEIL / "tuning_floor.json").read_text(encoding="utf-8"))
    assert floor["set"] == TUNING.file
    got = score_set(VEIL, TUNING)
    assert got.items == floor["items"]
    lost = [m["sentence"] for m in got.mismatches]
    assert got.right >= floor["right"], (
        f"tuning gold exact match fell to {got.right}/{got.items} (recorded {floor['right']}); "
        f"mismatches now: {lost}"
    )
