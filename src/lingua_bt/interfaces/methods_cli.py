"""``lingua methods list | show NAME | forget NAME | export DIR | import DIR``: the method store.

A thin layer over ``memory.store.MethodStore``: broken files are reported by name (the others still
list), ``import`` checks every file before writing any, and writes go through the store (atomic).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from lingua_bt.errors import MethodFileError, UsageError

if TYPE_CHECKING:  # the parser is built for every command: only running one imports more
    from rich.console import Console

    from lingua_bt.memory.store import MethodStore

EXIT_OK, EXIT_USAGE = 0, 2


def add_parser(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    cmd = sub.add_parser("methods", help="list, show, forget, export or import learned methods")
    cmd.add_argument(
        "--methods",
        metavar="DIR",
        help="methods directory (default $LINGUA_METHODS or the user data directory)",
    )
    action = cmd.add_subparsers(dest="action", required=True)
    action.add_parser("list", help="one row per method")
    action.add_parser("show", help="a method's file and its steps in words").add_argument("name")
    action.add_parser("forget", help="delete a method's file").add_argument("name")
    action.add_parser("export", help="copy every method file to DIR").add_argument("dir")
    action.add_parser("import", help="add the method files of DIR").add_argument("dir")


def run(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.memory.store import MethodStore, default_methods_dir

    store = MethodStore(Path(args.methods) if args.methods else default_methods_dir())
    return ACTIONS[args.action](store, args, console)


def _list(store: MethodStore, args: argparse.Namespace, console: Console) -> int:
    from rich.table import Table

    report = store.load()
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
    from lingua_bt.dialogue.explain import describe
    from lingua_bt.memory.store import read_file

    path = _existing(store, args.name)
    methods = read_file(path)
    console.print(path.read_text(encoding="utf-8"), markup=False, highlight=False)
    for m in methods:
        if m.body is not None:
            console.print(f"[bold]{m.signature}[/]: {describe(m.body, m)}.", highlight=False)
    return EXIT_OK


def _forget(store: MethodStore, args: argparse.Namespace, console: Console) -> int:
    _existing(store, args.name)
    store.forget(args.name)
    console.print(f"Forgot {args.name}.", markup=False)
    return EXIT_OK


def _export(store: MethodStore, args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.memory.store import MethodStore

    report = store.load()
    target = MethodStore(args.dir)
    labels = sorted({m.label for m in report.methods})
    for label in labels:
        target.save(label, [m for m in report.methods if m.label == label])
    console.print(f"Exported {len(labels)} method file(s) to {target.directory}.", markup=False)
    return EXIT_OK


def _import(store: MethodStore, args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.memory.store import read_file

    source = Path(args.dir)
    if not source.is_dir():
        raise UsageError(f"lingua methods import: {source} is not a directory")
    loaded, errors = [], []
    for path in sorted(source.glob("*.yaml")):
        try:
            loaded.append((path.stem, read_file(path)))
        except MethodFileError as err:
            errors.append(err)
    if errors:  # import all or nothing: a half-imported set of methods is hard to reason about
        for problem in errors:
            console.print(f"[red]{problem.message}[/]", highlight=False)
        return EXIT_USAGE
    for label, methods in loaded:
        store.save(label, methods)
    console.print(f"Imported {len(loaded)} method file(s) into {store.directory}.", markup=False)
    return EXIT_OK


def _existing(store: MethodStore, name: str) -> Path:
    path = store.path(name)
    if not path.exists():
        known = ", ".join(store.labels()) or "none"
        raise UsageError(
            f"lingua methods: no method {name!r} in {store.directory} (known: {known})"
        )
    return path


ACTIONS = {"list": _list, "show": _show, "forget": _forget, "export": _export, "import": _import}
