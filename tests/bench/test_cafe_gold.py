"""The frozen café held-out set is well formed, unchanged, and described truly by its README.

These tests read only the file's hash and its count by register: no row is shown.
"""

from __future__ import annotations

import hashlib
import json
import re
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
CAFE = REPO / "benchmarks" / "cafe"
HELD_OUT = CAFE / "heldout.jsonl"
CHECKER = REPO / "tools" / "check_cafe_gold.py"
SPEC = REPO.parent / "shared" / "data" / "cafe" / "domain_spec.txt"
needs_spec = pytest.mark.skipif(not SPEC.is_file(), reason="the café spec is not beside the repo")


def check(*files: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, str(CHECKER), *map(str, files)], capture_output=True, text=True
    )


def readme() -> str:
    return (CAFE / "README.md").read_text(encoding="utf-8")


@needs_spec
def test_every_held_out_goal_parses_and_uses_only_the_spec_s_atoms() -> None:
    result = check(HELD_OUT)
    assert result.returncode == 0, result.stderr
    assert "heldout.jsonl: 60 rows" in result.stdout


@needs_spec
@pytest.mark.parametrize(
    ("row", "complaint"),
    [
        ({"goal": "On_Pizza_Bar"}, "'Pizza' is not in <items>"),
        ({"goal": "IsClean_Table2"}, "'Table2' is not in <furniture>"),
        ({"goal": "Warm_ACTemperature"}, "unknown predicate 'Warm'"),
        ({"goal": "On_Cake"}, "On takes 2 argument(s)"),
        ({"goal": "Active_AC & (Closed_Curtain"}, "does not parse"),
        ({"goal": "Holding_Spoon ~Holding_Knife"}, "does not parse"),
        ({"goal": "Active_AC & ~Active_AC"}, "a contradiction"),
        ({"goal": None, "note": ""}, "a null goal needs a note"),
        ({"register": "shouting"}, "unknown register"),
        ({"text": "Would you be able to provide some chips at the third table?"}, "demonstrations"),
    ],
)
def test_the_checker_rejects_a_bad_row(
    tmp_path: Path, row: dict[str, object], complaint: str
) -> None:
    good = {"id": "t1", "text": "Pour a water.", "goal": "Exists_Water", "note": ""}
    path = tmp_path / "bad.jsonl"
    path.write_text(json.dumps(good | {"id": "t2"} | row) + "\n", encoding="utf-8")
    result = check(path)
    assert result.returncode == 1 and complaint in result.stderr, result.stderr


@needs_spec
def test_the_checker_rejects_a_duplicate_id(tmp_path: Path) -> None:
    row = json.dumps({"id": "t1", "text": "Sweep up.", "goal": "IsClean_Floor", "note": ""})
    path = tmp_path / "twice.jsonl"
    path.write_text(f"{row}\n{row}\n", encoding="utf-8")
    assert "duplicate id" in check(path).stderr


def test_the_held_out_set_is_unchanged_since_it_was_frozen() -> None:
    recorded = re.search(r"heldout\.jsonl sha256: ([0-9a-f]{64})", readme())
    assert recorded, "the README records the frozen file's hash"
    assert hashlib.sha256(HELD_OUT.read_bytes()).hexdigest() == recorded.group(1)


def test_the_readme_counts_each_register_truly() -> None:
    rows = [json.loads(line) for line in HELD_OUT.read_text(encoding="utf-8").splitlines()]
    table = {
        name: int(n) for name, n in re.findall(r"^\s*\| `([a-z-]+)` \| (\d+) \|", readme(), re.M)
    }
    assert table == Counter(row["register"] for row in rows)
