"""``lingua export`` and ``lingua import``: trees out to BehaviorTree.CPP v4, and back in; PDDL out.

A thin layer over ``lingua_bt.interop``: ``export`` writes one file (a method, an instruction's
tree, or the whole library), or with ``--format pddl`` the domain's methods as a PDDL domain and a
problem for a goal; ``import`` reads a BT.CPP v4 file into the methods store, checking all of it
before it saves anything.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import Console

from lingua_bt.errors import LinguaError, StoreError, UsageError

if TYPE_CHECKING:
    from lingua_bt.memory.registry import MethodRegistry
    from lingua_bt.memory.store import MethodStore

EXIT_OK, EXIT_USAGE = 0, 2


def _session(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    from lingua_bt.dialogue.session import Session
    from lingua_bt.domains import make_domain
    from lingua_bt.memory.store import default_methods_dir

    methods = Path(args.methods) if args.methods else default_methods_dir()
    return Session.open(make_domain(args.domain), methods)


def run_export(args: argparse.Namespace, console: Console) -> int:
    if args.format == "pddl":
        return _pddl(args, console)
    if args.goal or args.world or args.strips or args.env:
        raise UsageError("lingua export: --goal, --world, --strips and --env are for --format pddl")
    chosen = sum(bool(x) for x in (args.method, args.library, args.text))
    if chosen != 1:
        raise UsageError(
            "lingua export: give one of --method NAME, --library or an instruction, e.g. "
            'lingua export "put the block away"'
        )
    _write(_btcpp(_session(args), args), args.output, console)
    return EXIT_OK


def _pddl(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.dialogue.script import read_script, run_script
    from lingua_bt.dialogue.session import Session
    from lingua_bt.domains import make_domain
    from lingua_bt.interop.pddl import export_pddl, parse_goal, write_pddl
    from lingua_bt.memory.store import MethodStore, default_methods_dir

    if args.method or args.library or args.text:
        raise UsageError(
            "lingua export --format pddl writes all the domain's methods: no --method, "
            "--library or instruction (give the goal with --goal)"
        )
    session = Session(make_domain(args.domain, args.env))  # no store: a --world saves nothing
    directory = Path(args.methods) if args.methods else default_methods_dir()
    report = MethodStore(directory).load()
    for method in report.methods:
        session.methods.add(method)
    for err in report.errors:
        print(f"Left out: {err.message}", file=sys.stderr)
    if args.world:
        try:
            lines = Path(args.world).read_text(encoding="utf-8").splitlines()
        except (OSError, UnicodeDecodeError) as err:
            raise UsageError(f"lingua export: can't read {args.world}: {err}") from None
        for line in run_script(session, read_script(lines)):
            print(line, file=sys.stderr)  # what the script did, beside the PDDL on stdout
    methods, kb = list(session.methods), session.domain.kb
    goal = parse_goal(args.goal, kb, methods)
    files = export_pddl(methods, kb, goal, args.domain, strips=args.strips)
    if args.output is None:
        sys.stdout.write(files.text())
    else:
        written = write_pddl(files, Path(args.output))
        console.print(f"Wrote {', '.join(map(str, written))}.", markup=False, soft_wrap=True)
    if files.problem is None:
        print("No --goal, so no problem was written: only the domain.", file=sys.stderr)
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


def _undo(store: MethodStore, labels: list[str], before: MethodRegistry) -> str:
    """Put back the files of ``labels`` as they were before an import (the file of a label the
    import added is forgotten); what to tell the person."""
    try:
        for label in labels:
            if before.overloads(label):
                store.save(label, before.overloads(label))
            else:
                store.forget(label)
    except StoreError as err:
        return f"Some of the file was imported, and I could not undo it: {err.message}"
    return "Nothing was imported."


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
    before = MethodRegistry(m for m in session.methods if m.primitive is None)
    written: list[str] = []
    try:
        for label in labels:
            session.store.save(label, merged.overloads(label))
            written.append(label)
    except StoreError as err:  # a disk fault part-way: put back what was there
        console.print(f"[red]{err.message}[/]", highlight=False)
        console.print(_undo(session.store, written, before), markup=False)
        return EXIT_USAGE
    signatures = ", ".join(m.signature for m in imported.methods)
    console.print(
        f"Imported {len(imported.methods)} method(s) into {session.store.directory}: {signatures}.",
        markup=False,
        highlight=False,
    )
    return EXIT_OK
