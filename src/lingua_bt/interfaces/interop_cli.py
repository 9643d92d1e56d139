"""``lingua export`` and ``lingua import``: trees out to BehaviorTree.CPP v4, and back in.

A thin layer over ``lingua_bt.interop``: ``export`` writes one file (a method, an instruction's
tree, or the whole library), ``import`` reads a BT.CPP v4 file into the methods store, checking all
of it before it saves anything.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.console import Console

from lingua_bt.errors import LinguaError, UsageError

EXIT_OK, EXIT_USAGE = 0, 2


def _session(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    from lingua_bt.dialogue.session import Session
    from lingua_bt.domains import make_domain
    from lingua_bt.memory.store import default_methods_dir

    methods = Path(args.methods) if args.methods else default_methods_dir()
    return Session.open(make_domain(args.domain), methods)


def run_export(args: argparse.Namespace, console: Console) -> int:
    session = _session(args)
    chosen = sum(bool(x) for x in (args.method, args.library, args.text))
    if args.format == "pddl":
        from lingua_bt.interop.pddl import export_pddl

        if args.method or args.text:
            raise UsageError(
                "lingua export --format pddl writes the whole domain: no --method/TEXT"
            )
        text = export_pddl(session, args.goal)
    else:
        if chosen != 1:
            raise UsageError(
                "lingua export: give one of --method NAME, --library or an instruction, e.g. "
                'lingua export "put the block away"'
            )
        text = _btcpp(session, args)
    _write(text, args.output, console)
    return EXIT_OK


def _btcpp(session, args: argparse.Namespace) -> str:  # type: ignore[no-untyped-def]
    from lingua_bt.dialogue.scoring import WorldScorer
    from lingua_bt.interop.export import export_methods, export_tree
    from lingua_bt.language.parser import ParseContext
    from lingua_bt.trees.compiler import compile_frame, is_program

    methods, kb = session.methods, session.domain.kb
    if args.library:
        return str(export_methods(methods, kb))
    if args.method:
        overloads = methods.overloads(args.method)
        if not overloads:
            known = ", ".join(methods.labels())
            raise UsageError(f"lingua export: no method {args.method!r} (known: {known})")
        return str(export_methods(methods, kb, overloads))
    words = " ".join(args.text)
    result = session.parser.parse(words, ParseContext(scorer=WorldScorer(methods, kb)))
    if result.frame is None:
        assert result.error is not None
        raise UsageError(f"lingua export: {result.error.message}")
    if not is_program(result.frame):
        raise UsageError(f"lingua export: {words!r} is not something to do.")
    return str(export_tree(compile_frame(result.frame), methods, kb))


def _write(text: str, output: str | None, console: Console) -> None:
    if output is None:
        sys.stdout.write(text)
        return
    try:
        Path(output).write_text(text, encoding="utf-8")
    except OSError as err:
        raise UsageError(f"can't write {output}: {err.strerror}") from None
    console.print(f"Wrote {output}.", markup=False)


def run_import(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.interop.importer import import_file
    from lingua_bt.memory.recursion import find_cycles
    from lingua_bt.memory.registry import MethodRegistry

    path = Path(args.file)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise UsageError(f"lingua import: can't read {path}: {err}") from None
    session = _session(args)
    try:
        imported = import_file(text, session.methods, path.name)
    except LinguaError as err:
        console.print(f"[red]{err.message}[/]", highlight=False)
        console.print("Nothing was imported.", markup=False)
        return EXIT_USAGE
    for note in imported.notes:
        console.print(note, markup=False, highlight=False)
    labels = sorted({m.label for m in imported.methods})
    if args.dry_run or session.store is None:
        console.print(f"{path.name} is good: {len(imported.methods)} method(s).", markup=False)
        return EXIT_OK
    merged = MethodRegistry(m for m in session.methods if m.primitive is None)
    for method in imported.methods:
        merged.add(method)
    cycles = [  # methods that would call themselves for ever are refused here, as on load
        c
        for c in find_cycles([*merged, *session.domain.primitives()])
        if set(labels) & set(c.labels)
    ]
    if cycles:
        for cycle in cycles:
            console.print(f"[red]I won't import: {cycle}, so it would never finish.[/]")
        console.print("Nothing was imported.", markup=False)
        return EXIT_USAGE
    for label in labels:
        session.store.save(label, merged.overloads(label))
    signatures = ", ".join(m.signature for m in imported.methods)
    console.print(
        f"Imported {len(imported.methods)} method(s) into {session.store.directory}: {signatures}.",
        markup=False,
        highlight=False,
    )
    return EXIT_OK
