"""Corpus check (not a test): parse every VEIL-500 sentence, print coverage, latency and samples.

Usage: python tests/language/corpus_check.py [sentences.csv] [--sample N] [--seed S] [--fails N]
Prints the share of valid sentences that give a frame, latency percentiles, the cold start, and a
random sample of results in a compact rendering for eyeballing.
"""

from __future__ import annotations

import argparse
import csv
import random
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from render import render

DEFAULT = Path(__file__).resolve().parents[3] / "shared" / "data" / "veil500" / "sentences.csv"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("csv", nargs="?", default=str(DEFAULT))
    ap.add_argument("--sample", type=int, default=50)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--fails", type=int, default=40)
    ap.add_argument("--no-cold", action="store_true")
    args = ap.parse_args()
    if not args.no_cold:
        code = (
            "import time; t=time.perf_counter(); from lingua_bt.language.parser import parse; "
            "parse('pick up the block'); print(time.perf_counter()-t)"
        )
        out = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, check=True
        )
        print(f"cold start (import + first parse): {float(out.stdout):.3f} s")
    from lingua_bt.language.parser import parse

    with open(args.csv, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    parse("warm up")
    results = []
    t0 = time.perf_counter()
    for row in rows:
        res = parse(row["Sentence"])
        results.append((row, res))
    total = time.perf_counter() - t0
    valid = [(r, res) for r, res in results if r["Valid"].strip() != "0"]
    ok = sum(1 for _, res in valid if res.ok)
    times = sorted(res.parse_ms for _, res in results)
    q = statistics.quantiles(times, n=100)
    print(
        f"valid sentences: {ok}/{len(valid)} = {100 * ok / len(valid):.1f}% give a frame; "
        f"all rows: {sum(1 for _, r in results if r.ok)}/{len(results)}"
    )
    print(
        f"latency ms: median {statistics.median(times):.2f}  p90 {q[89]:.2f}  p99 {q[98]:.2f}  "
        f"max {times[-1]:.2f}  total {total:.1f} s"
    )
    internal = [
        (r, res)
        for r, res in results
        if res.error is not None and res.error.details.get("internal")
    ]
    for r, res in internal[:10]:
        print("INTERNAL", r["Sentence"], res.error.details["internal"])
    fails = [(r, res) for r, res in valid if not res.ok]
    rng = random.Random(args.seed)
    print(f"\n--- {min(args.fails, len(fails))} failures ---")
    for r, res in rng.sample(fails, min(args.fails, len(fails))):
        assert res.error is not None
        print(f"  {r['Sentence']!r}: {res.error.message}")
    print(f"\n--- {args.sample} random results ---")
    for r, res in rng.sample(valid, min(args.sample, len(valid))):
        print(f"  {r['Sentence']!r}\n      {render(res.frame) if res.ok else res.error}")


if __name__ == "__main__":
    main()
