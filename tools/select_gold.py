#!/usr/bin/env python3
"""Select the VEIL-500 sentences of the hand-annotated gold set, reproducibly.

All valid rows of sentences.csv (Valid is 1 or blank, i.e. != "0"), in file order,
shuffled with random.Random(500); the first 340 are printed as JSONL with keys
sample_id, sentence_id, sentence.

Usage: python3 tools/select_gold.py [path/to/sentences.csv]
"""

import csv
import json
import os
import random
import sys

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


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else DEFAULT
    with open(path, newline="", encoding="utf-8") as f:
        rows = [r for r in csv.DictReader(f) if r["Valid"].strip() != "0"]
    random.Random(SEED).shuffle(rows)
    for r in rows[:COUNT]:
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
