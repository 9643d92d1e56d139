#!/usr/bin/env python3
"""Select the VEIL-500 sentences of the hand-annotated gold sets, reproducibly.

Default (the tuning gold set, benchmarks/veil/veil_gold.jsonl): the valid rows
of sentences.csv (Valid is 1 or blank, i.e. != "0"), in file order, shuffled
with random.Random(500); the first 340 are printed as JSONL with keys
sample_id, sentence_id, sentence.

--held-out (the older held-out set, benchmarks/veil/veil_gold_heldout.jsonl):
the valid rows that are NOT among the first set's 340, kept in file order,
shuffled with random.Random(2026); the first 160 are printed in the same
JSONL format.

--fresh (the fresh held-out set, benchmarks/veil/heldout_fresh.jsonl): ALL
2198 rows, valid and invalid alike (so sentences that are not commands appear
at their natural rate), minus the 500 rows of the two sets above (compared by
sample_id + sentence_id), kept in file order, shuffled with
random.Random(1212); the first 200 are printed in the same JSONL format.
The Valid column is not printed: the annotator does not see it.

Usage: python3 tools/select_gold.py [--held-out | --fresh] [path/to/sentences.csv]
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
FRESH_SEED = 1212
FRESH_COUNT = 200


def read_all(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def is_valid(row):
    return row["Valid"].strip() != "0"


def key(row):
    return (int(row["Sample ID"]), int(row["Sentence ID"]))


def first_set(valid_rows):
    rows = list(valid_rows)
    random.Random(SEED).shuffle(rows)
    return rows[:COUNT]


def held_out_set(valid_rows):
    taken = {key(r) for r in first_set(valid_rows)}
    rest = [r for r in valid_rows if key(r) not in taken]
    random.Random(HELD_OUT_SEED).shuffle(rest)
    return rest[:HELD_OUT_COUNT]


def fresh_set(all_rows):
    valid = [r for r in all_rows if is_valid(r)]
    taken = {key(r) for r in first_set(valid) + held_out_set(valid)}
    rest = [r for r in all_rows if key(r) not in taken]
    random.Random(FRESH_SEED).shuffle(rest)
    return rest[:FRESH_COUNT]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("path", nargs="?", default=DEFAULT, help="path to sentences.csv")
    which = ap.add_mutually_exclusive_group()
    which.add_argument(
        "--held-out",
        action="store_true",
        help="select the older held-out set (valid rows not in the first 340, "
        "shuffled with random.Random(2026), first 160)",
    )
    which.add_argument(
        "--fresh",
        action="store_true",
        help="select the fresh held-out set (all rows not in the other two sets, "
        "shuffled with random.Random(1212), first 200)",
    )
    args = ap.parse_args()
    rows = read_all(args.path)
    valid = [r for r in rows if is_valid(r)]
    if args.fresh:
        selected = fresh_set(rows)
    elif args.held_out:
        selected = held_out_set(valid)
    else:
        selected = first_set(valid)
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
