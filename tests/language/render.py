"""A compact one-line rendering of frames, for eyeballing parser output."""

from __future__ import annotations

from typing import Any


def render(f: Any) -> str:
    """Render a frame compactly: tasks as name(args), objects as noun[details]."""
    r = render
    if f is None:
        return "None"
    t = f.type
    if t == "task":
        return f"{f.name}{'!' if f.negated else ''}(" + ", ".join(r(a) for a in f.args) + ")"
    if t == "object":
        s = f.noun
        extra = []
        if f.adjectives:
            extra.append("+".join(f.adjectives))
        if f.determiner:
            extra.append("det=" + f.determiner)
        extra.append(
            f"{f.cardinality.kind}{f.cardinality.n if f.cardinality.n is not None else ''}"
        )
        if f.amount:
            extra.append("amt=" + f.amount)
        for rel in f.relations:
            extra.append(f"{rel.preposition}:{r(rel.object)}")
        if f.negated_adjectives:
            extra.append("not:" + "+".join(f.negated_adjectives))
        return s + "[" + ",".join(extra) + "]"
    if t == "anaphora":
        return f"@{f.word or '_'}={r(f.resolved) if f.resolved else '?'}"
    if t in ("agent", "speaker", "affirmative", "negative", "terminal", "cancel"):
        return t
    if t == "set":
        return "{" + f" {f.connective} ".join(r(i) for i in f.items) + "}"
    if t in ("sequence", "selector"):
        return t[:3].upper() + "(" + "; ".join(r(c) for c in f.children) + ")"
    if t == "if":
        return f"IF({r(f.condition)} ? {r(f.then)} : {r(f.else_)})"
    if t == "when":
        return f"WHEN{'EVER' if f.persistent else ''}({r(f.condition)} -> {r(f.body)})"
    if t in ("while", "until"):
        return f"{t.upper()}({r(f.condition)}, {r(f.body)})"
    if t == "repeat":
        return f"REPEAT({f.times}, {r(f.body)})"
    if t == "for_duration":
        return f"FOR({f.seconds:g}, {r(f.body)})"
    if t == "assertion":
        p = f.property
        ps = p.get("adjective") or (p.get("preposition") + ":" + r(p.get("object")))
        return (
            f"{'TOLD ' if f.told else ''}{'NOT ' if f.negated else ''}ASSERT({r(f.subject)} {ps})"
        )
    if t == "not":
        return f"NOT({r(f.child)})"
    if t == "statement":
        return f"STMT {f.name}(" + ", ".join(r(a) for a in f.args) + ")"
    if t == "question":
        return f"Q[{f.kind}]({r(f.task)})"
    if t == "forget":
        return f"FORGET({r(f.task)})"
    return t


if __name__ == "__main__":
    import sys

    from lingua_bt.language.parser import parse

    for s in sys.argv[1:]:
        res = parse(s)
        out = render(res.frame) if res.ok else (res.error.to_dict() if res.error else None)
        print(f"{res.parse_ms:6.2f}ms {s!r}\n        -> {out}")
