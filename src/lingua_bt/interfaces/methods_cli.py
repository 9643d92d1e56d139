"""``lingua methods list | show NAME | forget NAME | export DIR | import DIR``: the method store.

A thin layer over ``memory.store.MethodStore``: broken files are reported by name (the others still
list), names are checked before any path is built from them, ``import`` checks every file (and
that nothing imported would call itself for ever) before writing any, and writes go through the
store (atomic, locked, merged).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.console import Console
from rich.table import Table

from lingua_bt.errors import MethodFileError, UsageError
from lingua_bt.memory.method import Method
from lingua_bt.memory.recursion import find_cycles
from lingua_bt.memory.store import MethodStore, default_methods_dir, read_file

EXIT_OK, EXIT_USAGE = 0, 2


def run(args: argparse.Namespace, console: Console) -> int:
    store = MethodStore(Path(args.methods) if args.methods else default_methods_dir())
    store.check_directory()
    return ACTIONS[args.action](store, args, console)


def all_primitives() -> list[Method]:
    """Every domain's primitives: the store is shared by domains, and a call that a primitive
    takes is never a recursion."""
    from lingua_bt.domains import DOMAINS

    return [m for cls in DOMAINS.values() for m in cls().primitives()]


def _list(store: MethodStore, args: argparse.Namespace, console: Console) -> int:
    report = store.load(all_primitives())
    table = Table(title=f"Methods in {store.directory}")
    for column in ("label", "signature", "steps", "effects", "learned", "taught as"):
        table.add_column(column)
    for m in report.methods:
        steps = len(m.step_parameters()) if m.body is not None else 0
        table.add_row(
            m.label,
            m.signature,
            str(steps),
            ", ".join(map(str, m.effects)) or "-",
            "yes" if m.learned else "no",
            m.words,
        )
    console.print(table)
    for err in report.errors:
        console.print(f"[red]{err.message}[/]", highlight=False)
    return EXIT_OK


def _show(store: MethodStore, args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.dialogue.explain import robot_words

    path = _existing(store, args.name)
    methods = read_file(path)
    console.print(path.read_text(encoding="utf-8"), markup=False, highlight=False)
    for m in methods:
        if m.body is not None:
            console.print(
                f"[bold]{m.signature}[/]: {robot_words(m).step(m.body)}.", highlight=False
            )
    return EXIT_OK


def _forget(store: MethodStore, args: argparse.Namespace, console: Console) -> int:
    _existing(store, args.name)
    store.forget(args.name)
    console.print(f"Forgot {args.name}.", markup=False)
    return EXIT_OK


def _export(store: MethodStore, args: argparse.Namespace, console: Console) -> int:
    report = store.load(all_primitives())
    target = MethodStore(args.dir)
    target.check_directory()  # onto a file: one line, nothing written
    labels = sorted({m.label for m in report.methods})
    for label in labels:
        target.save(label, [m for m in report.methods if m.label == label])
    console.print(f"Exported {len(labels)} method file(s) to {target.directory}.", markup=False)
    for err in report.errors:  # what could not be exported, and why
        console.print(f"[red]{err.message}[/]", highlight=False)
    return EXIT_OK


def _import(store: MethodStore, args: argparse.Namespace, console: Console) -> int:
    source = Path(args.dir)
    if not source.is_dir():
        raise UsageError(f"lingua methods import: {source} is not a directory")
    loaded: list[tuple[str, list[Method]]] = []
    problems: list[str] = []
    for path in sorted(source.glob("*.yaml")):
        try:
            loaded.append((path.stem, read_file(path)))
        except MethodFileError as err:
            problems.append(err.message)
    if not problems:  # would the imported methods, with those already here, call themselves?
        incoming = {(m.label, _types(m)) for _, group in loaded for m in group}
        kept = [m for m in store.load().methods if (m.label, _types(m)) not in incoming]
        every = [*kept, *(m for _, group in loaded for m in group), *all_primitives()]
        labels = {label for label, _ in loaded}
        problems = [
            f"I won't import: {cycle}, so it would never finish."
            for cycle in find_cycles(every)
            if labels & set(cycle.labels)
        ]
    if problems:  # import all or nothing: a half-imported set of methods is hard to reason about
        for problem in problems:
            console.print(f"[red]{problem}[/]", highlight=False)
        return EXIT_USAGE
    for _, methods in loaded:
        for method in methods:
            store.add(method)  # merged: overloads of other types already here stay
    console.print(f"Imported {len(loaded)} method file(s) into {store.directory}.", markup=False)
    return EXIT_OK


def _types(method: Method) -> tuple[str, ...]:
    return tuple(p.type for p in method.params)


def _existing(store: MethodStore, name: str) -> Path:
    path = store.path(name)  # refuses a name that is not a plain label (no paths)
    if not path.exists():
        known = ", ".join(store.labels()) or "none"
        raise UsageError(
            f"lingua methods: no method {name!r} in {store.directory} (known: {known})"
        )
    return path


ACTIONS = {"list": _list, "show": _show, "forget": _forget, "export": _export, "import": _import}
