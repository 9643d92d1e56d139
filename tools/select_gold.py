#!/usr/bin/env python3
"""Select the VEIL-500 sentences of the hand-annotated gold sets, reproducibly.

All valid rows of sentences.csv (Valid is 1 or blank, i.e. != "0"), in file order.

Default (the first gold set, veil_gold.jsonl): the valid rows shuffled with
random.Random(500); the first 340 are printed as JSONL with keys sample_id,
sentence_id, sentence.

--held-out (the held-out set, veil_gold_heldout.jsonl): the valid rows that are
NOT among the first set's 340, kept in file order, shuffled with
random.Random(2026); the first 160 are printed in the same JSONL format.

Usage: python3 tools/select_gold.py [--held-out] [path/to/sentences.csv]
"""

import argparse
import csv
import json
import os
import random

DEFAULT = os.path.join(
    os.path.dirname(os.path.abspath(__file__)),
    "..",
    "..",
    "shared",
    "data",
    "veil500",
    "sentences.csv",
)
SEED = 500
COUNT = 340
HELD_OUT_SEED = 2026
HELD_OUT_COUNT = 160


def read_valid(path):
    with open(path, newline="", encoding="utf-8") as f:
        return [r for r in csv.DictReader(f) if r["Valid"].strip() != "0"]


def first_set(rows):
    rows = list(rows)
    random.Random(SEED).shuffle(rows)
    return rows[:COUNT]


def held_out_set(rows):
    taken = {id(r) for r in first_set(rows)}
    rest = [r for r in rows if id(r) not in taken]
    random.Random(HELD_OUT_SEED).shuffle(rest)
    return rest[:HELD_OUT_COUNT]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("path", nargs="?", default=DEFAULT, help="path to sentences.csv")
    ap.add_argument(
        "--held-out",
        action="store_true",
        help="select the held-out set (valid rows not in the first 340, "
        "shuffled with random.Random(2026), first 160)",
    )
    args = ap.parse_args()
    rows = read_valid(args.path)
    selected = held_out_set(rows) if args.held_out else first_set(rows)
    for r in selected:
        print(
            json.dumps(
                {
                    "sample_id": int(r["Sample ID"]),
                    "sentence_id": int(r["Sentence ID"]),
                    "sentence": r["Sentence"],
                }
            )
        )


if __name__ == "__main__":
    main()
