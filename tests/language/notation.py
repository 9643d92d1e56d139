"""Frame -> compact tree notation (docs/notation.md), only for comparing with the gold set here.

The real renderer belongs to the compiler; this small one lets corpus_check measure agreement.
"""

from __future__ import annotations

from typing import Any

from lingua_bt.language import frames as F


def _arg(f: Any) -> list[str]:
    if isinstance(f, F.Anaphora):
        return _arg(f.resolved) if f.resolved is not None else [f.word or "it"]
    if isinstance(f, F.SetFrame):
        return [a for i in f.items for a in _arg(i)]
    if isinstance(f, F.Speaker):
        return ["me"]
    if isinstance(f, F.Agent):
        return ["you"]
    return [getattr(f, "noun", f.type)]


def _q(*xs: str) -> str:
    return ", ".join(f'"{x}"' for x in xs)


def notation(f: Any) -> str:
    """Render a frame in the paper's notation."""
    if isinstance(f, F.Task):
        sets = [(k, a) for k, a in enumerate(f.args) if isinstance(_res(a), F.SetFrame)]
        if sets:
            k, s = sets[0]
            s = _res(s)
            calls = [
                notation(
                    F.Task(
                        f.name, f.verb, f.particle, (*f.args[:k], i, *f.args[k + 1 :]), f.negated
                    )
                )
                for i in s.items
            ]
            return f"{'Sequence' if s.connective == 'and' else 'Selector'}({', '.join(calls)})"
        args = [a for x in f.args for a in _arg(x)]
        inner = f'Subtree("{f.name}"' + (", " + _q(*args) if args else "") + ")"
        return f"Not({inner})" if f.negated else inner
    if isinstance(f, F.Sequence):
        parts = [notation(c) for c in f.children]
        flat = [p[len("Sequence(") : -1] if p.startswith("Sequence(") else p for p in parts]
        return f"Sequence({', '.join(flat)})"
    if isinstance(f, F.Selector):
        return f"Selector({', '.join(notation(c) for c in f.children)})"
    if isinstance(f, F.If):
        if f.else_ is None:
            return f"Selector(Inverter({notation(f.condition)}), {notation(f.then)})"
        return (
            f"Selector(Sequence({notation(f.condition)}, {notation(f.then)}), {notation(f.else_)})"
        )
    if isinstance(f, F.When):
        return (
            f"{'Whenever' if f.persistent else 'When'}({notation(f.condition)}, {notation(f.body)})"
        )
    if isinstance(f, (F.While, F.Until)):
        return f"{type(f).__name__}({notation(f.condition)}, {notation(f.body)})"
    if isinstance(f, F.Repeat):
        return f'Repeat("{f.times if f.times is not None else "forever"}", {notation(f.body)})'
    if isinstance(f, F.ForDuration):
        return f'ForDuration("{f.seconds:g}", {notation(f.body)})'
    if isinstance(f, F.Assertion):
        subj = _arg(f.subject)[0]
        p = f.property
        body = (
            f"Assert({_q(subj, p['adjective'])})"
            if "adjective" in p
            else f"Assert({_q(subj, p['preposition'], _arg(p['object'])[0])})"
        )
        body = f"Inverter({body})" if f.negated else body
        return f"Tell({body})" if f.told else body
    if isinstance(f, F.Not):
        return f"Inverter({notation(f.child)})"
    if isinstance(f, F.Statement):
        return f'Subtree("{f.name}", {_q(*[a for x in f.args for a in _arg(x)])})'
    if isinstance(f, (F.Affirmative, F.Negative, F.Terminal)):
        return f"{type(f).__name__}()"
    return f.type


def _res(a: Any) -> Any:
    return a.resolved if isinstance(a, F.Anaphora) and a.resolved is not None else a
