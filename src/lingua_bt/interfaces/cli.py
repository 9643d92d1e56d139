"""The ``lingua`` command: a thin layer over the library.

Exit codes: 0 success (for ``run``: the script ran to its end, whatever the robot did); 1 the input
was not understood (``parse``); 2 a usage error (bad option, missing file, unknown domain, a bad
script line, a disk that refuses a write); 70 an internal error (a bug, reported in one line); 141
the reader of our output went away (``| head``). Errors are one clear line on stderr, never a
traceback.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import Console

from lingua_bt import __version__
from lingua_bt.errors import LinguaError, UsageError
from lingua_bt.interfaces.options import (
    CommandParser,
    fill_defaults,
    int_in,
    positive_seconds,
    rate,
    shared,
)
from lingua_bt.interfaces.transcript import print_line

if TYPE_CHECKING:
    from lingua_bt.language.parser import Parser

EXIT_OK, EXIT_NOT_UNDERSTOOD, EXIT_USAGE = 0, 1, 2
EXIT_INTERNAL = 70  # a bug (sysexits' EX_SOFTWARE), reported in one line
EXIT_BROKEN_PIPE = 141  # what a shell reports for a writer whose reader went away


ENV_HELP = (
    "household home: kitchen1..10, livingRoom1..10 (VEIL-500) or an environment file "
    "(default kitchen3)"
)


def settings(cmd: argparse.ArgumentParser) -> None:
    """``--set``: change a parser setting for this run (language/data/costs.yaml and
    closed_class.yaml list them)."""
    cmd.add_argument(
        "--set",
        metavar="NAME=VALUE",
        action="append",
        default=[],
        help="change a parser setting for this run, e.g. costs.fragment_penalty=0 "
        "(repeatable; the names are in lingua_bt/language/data/costs.yaml)",
    )


def language_parser(overrides: Sequence[str]) -> Parser | None:
    """A parser with the ``--set`` overrides (None: the default parser)."""
    if not overrides:
        return None
    from lingua_bt.language.config import load_config
    from lingua_bt.language.parser import Parser

    return Parser(config=load_config(overrides))


def build_parser() -> argparse.ArgumentParser:
    p = CommandParser(prog="lingua", description="Teach a robot new tasks in plain English.")
    p.add_argument("--version", action="version", version=f"lingua-bt {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=CommandParser)

    parse = sub.add_parser("parse", help="parse an instruction and print its tree")
    parse.add_argument("text", nargs="*", help="the instruction")
    parse.add_argument("--json", action="store_true", help="print the frame as JSON")
    parse.add_argument(
        "--jsonl",
        metavar="FILE",
        help="parse one utterance per line of FILE ('-' for stdin), print one JSON object per line",
    )
    settings(parse)

    robot = ("domain", "env", "methods", "show_tree", "max_ticks")
    shared(sub.add_parser("chat", help="talk to a simulated robot"), *robot)
    run = shared(sub.add_parser("run", help="play a dialogue script"), *robot)
    run.add_argument("script", help="script file (one turn per line; '-' for stdin)")
    run.add_argument("--state-json", metavar="FILE", help="write the final world state here")
    run.add_argument(
        "--btlog",
        metavar="FILE",
        help="also replay the script on BehaviorTree.CPP and record a Groot2 .btlog of it",
    )
    run.add_argument(
        "--quiet", action="store_true", help="no 'Done: ...' after each job (failures are said)"
    )
    demo = sub.add_parser(
        "demo",
        help="the tabletop robot sorting blocks (--methods default: a fresh, empty temporary "
        "directory, so the whole lesson is played)",
    )
    shared(demo, "methods", "show_tree", "max_ticks")
    serve = sub.add_parser("serve", help="live web viewer: talk to the robot, watch its tree")
    shared(serve, "domain", "env", "methods")
    serve.add_argument(
        "--host",
        default="127.0.0.1",
        help="address to listen on (default 127.0.0.1: this machine only)",
    )
    serve.add_argument(
        "--port", type=int_in(0, 65535), default=8000, help="port (default 8000; 0: any free)"
    )
    serve.add_argument(
        "--rate", type=rate, default=20.0, help="ticks per second, up to 1000 (default 20)"
    )
    serve.add_argument(
        "--allow-remote",
        action="store_true",
        help="allow a --host beyond this machine; every request then needs the access token",
    )
    serve.add_argument(
        "--token",
        help="the access token for --allow-remote (default $LINGUA_TOKEN, else a random one)",
    )
    serve.add_argument(
        "--trust-proxy",
        metavar="ADDR",
        help="trust X-Forwarded-For from this proxy address (default: trust no proxy)",
    )
    bench = sub.add_parser("bench", help="benchmarks (print a table, write CSV)")
    benches = bench.add_subparsers(dest="bench_command", required=True, parser_class=CommandParser)
    planner = benches.add_parser(
        "planner", help="the planner beside Fast Downward and pyperplan as problems grow"
    )
    planner.add_argument(
        "--out",
        metavar="DIR",
        default="bench-results",
        help="where to write planner.csv and planner_growth.png (default ./bench-results)",
    )
    planner.add_argument("--quick", action="store_true", help="small problems only")
    planner.add_argument(
        "--repeat", type=int_in(1, 1000), default=3, help="runs per problem (default 3)"
    )
    planner.add_argument(
        "--no-compare", action="store_true", help="skip Fast Downward and pyperplan"
    )
    planner.add_argument(
        "--timeout",
        type=positive_seconds,
        default=120.0,
        help="seconds another planner may take on one problem (default 120)",
    )
    trees = benches.add_parser(
        "trees", help="a tick of compiled trees vs plain py_trees; idle waiting triggers"
    )
    trees.add_argument(
        "--out",
        metavar="DIR",
        default="bench-results",
        help="where to write trees.csv and trees.png (default ./bench-results)",
    )
    trees.add_argument("--quick", action="store_true", help="small shapes, short timings")
    trees.add_argument(
        "--repeat", type=int_in(1, 100), default=3, help="interleaved repeats (default 3)"
    )
    veil = benches.add_parser("veil", help="the language stage on VEIL-500, beside the original")
    veil.add_argument(
        "--data", metavar="DIR", help="VEIL-500 folder (default ../shared/data/veil500)"
    )
    veil.add_argument(
        "--gold",
        metavar="DIR",
        help="folder of the hand-annotated gold sets (default benchmarks/veil of the checkout)",
    )
    veil.add_argument(
        "--out",
        metavar="DIR",
        default="bench-results",
        help="where to write the CSVs and the chart (default ./bench-results)",
    )
    veil.add_argument("--limit", type=int_in(1), help="a random sample of N sentences")
    veil.add_argument("--seed", type=int_in(0), default=0, help="seed of the sample (default 0)")
    golden = veil.add_mutually_exclusive_group()
    golden.add_argument(
        "--golden-diff",
        action="store_true",
        help="only compare every sentence's tree and frame with the corpus golden "
        "(exit 1 if anything changed)",
    )
    golden.add_argument(
        "--golden-update",
        action="store_true",
        help="only rewrite the corpus golden from the current outputs (review its git diff)",
    )
    household = benches.add_parser(
        "household", help="VEIL-500 instructions carried out in their homes: task success"
    )
    household.add_argument(
        "--data", metavar="DIR", help="VEIL-500 folder (default ../shared/data/veil500)"
    )
    household.add_argument("--limit", type=int_in(1), help="a random sample of N interactions")
    household.add_argument(
        "--seed", type=int_in(0), default=0, help="seed of the sample (default 0)"
    )
    household.add_argument(
        "--jobs", type=int_in(1, 64), default=1, help="worker processes (default 1)"
    )
    household.add_argument(
        "--out",
        metavar="DIR",
        default="bench-results",
        help="where to write the CSV, JSONL and chart (default ./bench-results)",
    )
    settings(veil)
    from lingua_bt.interfaces import interop_cli, methods_cli
    from lingua_bt.interfaces.web import soak

    soak.add_parser(benches)
    methods_cli.add_parser(sub, shared)
    interop_cli.add_parsers(sub)
    return p


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    return fill_defaults(build_parser().parse_args(argv))


def main(argv: Sequence[str] | None = None) -> int:
    _tolerant_streams()
    # piped output (files, CI logs) gets wide lines rather than rich's 80-column default
    console = Console(highlight=False, width=None if sys.stdout.isatty() else 160)
    try:
        args = parse_args(argv)
        return COMMANDS[args.command](args, console)
    except LinguaError as err:
        print(f"lingua: {err.message}", file=sys.stderr)  # one line, never wrapped
        return EXIT_USAGE
    except KeyboardInterrupt:
        return 130
    except (
        BrokenPipeError
    ):  # the reader went away (``lingua parse --jsonl f | head``): stop quietly
        with contextlib.suppress(OSError):
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())  # so the interpreter's last flush is silent
        return EXIT_BROKEN_PIPE
    except OSError as err:  # a disk or file fault not caught nearer: one line, never a traceback
        where = f" ({err.filename})" if err.filename else ""
        print(f"lingua: {err.strerror or err}{where}", file=sys.stderr)
        return EXIT_USAGE
    except Exception as err:
        if os.environ.get("LINGUA_DEBUG"):
            raise
        logging.getLogger(__name__).debug("internal error", exc_info=err)
        print(
            f"lingua: internal error ({type(err).__name__}: {err}); this is a bug. "
            "Set LINGUA_DEBUG=1 to see the traceback.",
            file=sys.stderr,
        )
        return EXIT_INTERNAL


def _tolerant_streams() -> None:
    """Undecodable input and unencodable output are replaced, never a traceback."""
    for stream, errors in (
        (sys.stdin, "replace"),
        (sys.stdout, "replace"),
        (sys.stderr, "replace"),
    ):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            with contextlib.suppress(ValueError, OSError):
                reconfigure(errors=errors)


# --- commands ---------------------------------------------------------------------------------
def cmd_parse(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.pipeline import parse_json

    parser = language_parser(args.set)
    if args.jsonl:
        source = sys.stdin if args.jsonl == "-" else _open(args.jsonl)
        for line in source:
            out = parse_json(line.rstrip("\n"), parser=parser)
            print(json.dumps(out, ensure_ascii=False), flush=False)
        return EXIT_OK
    if not args.text:
        raise UsageError('lingua parse: give an instruction, e.g. lingua parse "pick up the block"')
    out = parse_json(" ".join(args.text), parser=parser)
    if args.json:
        print(json.dumps(out, ensure_ascii=False))
    elif out["ok"]:
        print(out["tree"] or json.dumps(out["frame"]))  # plain print: never wrapped
    else:
        print(out["error"]["message"], file=sys.stderr)
    return EXIT_OK if out["ok"] else EXIT_NOT_UNDERSTOOD


def _open(path: str):  # type: ignore[no-untyped-def]
    """A text file to read line by line (a UTF-8 byte-order mark is dropped)."""
    if Path(path).is_dir():
        raise UsageError(f"can't read {path}: it is a directory")
    try:
        return open(path, encoding="utf-8-sig", errors="replace")
    except OSError as err:
        raise UsageError(f"can't read {path}: {err.strerror}") from None


def _session(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    from lingua_bt.dialogue.session import Session
    from lingua_bt.domains import make_domain
    from lingua_bt.memory.store import MethodStore, default_methods_dir

    store = MethodStore(Path(args.methods) if args.methods else default_methods_dir())
    store.check_directory()  # --methods naming a file: one line, before anything runs
    return Session(make_domain(args.domain, args.env), store)


def _writable_target(path: str) -> Path:
    """A file we will write at the end: its directory must exist now, not after the whole run."""
    target = Path(path)
    parent = target.parent if str(target.parent) else Path(".")
    if target.is_dir():
        raise UsageError(f"--state-json {path}: that is a directory, not a file")
    if not parent.is_dir():
        raise UsageError(f"--state-json {path}: the directory {parent} does not exist")
    if not os.access(parent, os.W_OK):
        raise UsageError(f"--state-json {path}: the directory {parent} is not writable")
    return target


def cmd_run(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.dialogue.script import Turn, close, read_script, run_script

    state = _writable_target(args.state_json) if args.state_json else None
    name = "stdin" if args.script == "-" else args.script
    script = sys.stdin if args.script == "-" else _open(args.script)
    if args.btlog:
        return _run_with_btlog(args, console, list(read_script(script)), state)
    session = _session(args)
    bad: list[int] = []

    def report(turn: Turn, err: LinguaError) -> None:  # a bad line is named; the rest still runs
        bad.append(turn.line_no)
        print(f"lingua: {name} line {turn.line_no}: {err.message}", file=sys.stderr)

    turns = read_script(script)
    for line in run_script(session, turns, args.max_ticks, quiet=args.quiet, on_error=report):
        print_line(console, line)
        if args.show_tree and line.speaker == "H":
            console.print(session.tree_text(), markup=False)
    for line in close(session):
        print_line(console, line)
    _warn_unsaved(session)
    _write_state(state, session)
    return EXIT_USAGE if bad else EXIT_OK


def _write_state(state: Path | None, session) -> None:  # type: ignore[no-untyped-def]
    """The ``--state-json`` document, written atomically (its directory was checked first)."""
    from lingua_bt.memory.files import atomic_write

    if state is not None:
        text = json.dumps(session.domain.state(), indent=1) + "\n"
        try:
            atomic_write(state, text.encode("utf-8"))
        except OSError as err:
            raise UsageError(f"can't write {state}: {err.strerror}") from None


def _warn_unsaved(session) -> None:  # type: ignore[no-untyped-def]
    """Lessons a disk refused are lost when the process ends: say so, once, at the end."""
    if session.unsaved:
        labels = ", ".join(sorted({label for label, _ in session.unsaved}))
        print(
            f"lingua: {len(session.unsaved)} lesson(s) could not be saved ({labels}); "
            "type @save DIR in chat to write them elsewhere before quitting.",
            file=sys.stderr,
        )


def _run_with_btlog(  # type: ignore[no-untyped-def]
    args: argparse.Namespace,
    console: Console,
    turns: list,  # type: ignore[type-arg]
    state: Path | None,
):
    """The script as usual, then again on BehaviorTree.CPP with each job logged for Groot2."""
    from lingua_bt.domains import make_domain
    from lingua_bt.interop import engine

    if not engine.available():
        raise UsageError(
            "lingua run --btlog needs BehaviorTree.CPP: pip install 'lingua-bt[btcpp]'"
        )
    from lingua_bt.interop.replay import RecordingSession, differences, learned, play_btcpp, record
    from lingua_bt.memory.store import MethodStore, default_methods_dir

    methods = Path(args.methods) if args.methods else default_methods_dir()
    session = RecordingSession(make_domain(args.domain), MethodStore(methods))
    start = learned(session)
    for line in record(session, turns, args.max_ticks):
        print_line(console, line)
        if args.show_tree and line.speaker == "H":
            console.print(session.tree_text(), markup=False)
    _write_state(state, session)
    run = play_btcpp(args.domain, start, turns, session.exported, args.max_ticks, Path(args.btlog))
    logs = ", ".join(map(str, run.btlogs)) or "no file: nothing ran"
    console.print(
        f"BT.CPP replay: {run.loaded} job(s) ticked {run.ticks} times; {logs}.", markup=False
    )
    for why in session.unexported:
        console.print(f"Not replayed: {why}", markup=False)
    diff = differences(session.domain.state(), run.state)
    verdict = (
        "the same world as lingua" if not diff else "a different world: " + "; ".join(diff[:3])
    )
    console.print(f"It ended in {verdict}.", markup=False, highlight=False)
    return EXIT_OK


def cmd_chat(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.dialogue.script import close, read_script, run_script
    from lingua_bt.text import clean_text

    session = _session(args)
    console.print(
        f"[bold]lingua chat[/] — {session.domain.description}. "
        "Type an instruction; @directives work too; Ctrl-D to quit."
    )
    for line in session.transcript:
        print_line(console, line)
    piped = not sys.stdin.isatty()
    while True:
        try:
            text = clean_text(console.input("[bold cyan]H:[/] "))
        except EOFError:
            console.print()
            for line in close(session):
                print_line(console, line)
            _warn_unsaved(session)
            return EXIT_OK
        if piped:
            console.print(text, markup=False)  # echo what was read, so the transcript reads well
        if not text:
            continue
        try:  # one line, handled exactly as a line of a script
            for line in run_script(session, read_script([text]), args.max_ticks):
                if line.speaker != "H":
                    print_line(console, line)
        except UsageError as err:
            console.print(err.message, markup=False)
            continue
        if args.show_tree:
            console.print(session.tree_text(), markup=False)


def cmd_demo(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.interfaces.demo import run_demo

    methods = Path(args.methods) if args.methods else None
    return run_demo(console, methods, args.show_tree, args.max_ticks)


def cmd_serve(args: argparse.Namespace, console: Console) -> int:
    try:
        from lingua_bt.interfaces.web.app import serve
        from lingua_bt.interfaces.web.security import Exposure
    except ImportError as err:
        raise UsageError(
            f"lingua serve needs the web extra ({err.name} is missing): "
            "pip install 'lingua-bt[web]'"
        ) from None
    exposure = Exposure.for_host(args.host, args.allow_remote, args.token, args.trust_proxy)
    session = _session(args)
    shown = f"[{args.host}]" if ":" in args.host else args.host
    query = f"?token={exposure.token}" if exposure.token else ""
    console.print(
        f"[bold]lingua serve[/] — {session.domain.description}: "
        f"http://{shown}:{args.port}/{query}  (Ctrl-C to stop)",
        highlight=False,
        markup=True,
    )
    for warning in exposure.warnings():
        print(f"lingua serve: WARNING: {warning}", file=sys.stderr)
    serve(session, host=args.host, port=args.port, rate_hz=args.rate, exposure=exposure)
    return EXIT_OK


def cmd_bench(args: argparse.Namespace, console: Console) -> int:
    if args.bench_command == "planner":
        from lingua_bt.bench import planner, planner_report

        rows = planner.run(
            quick=args.quick,
            repeat=args.repeat,
            compare=not args.no_compare,
            timeout=max(1.0, args.timeout),
            progress=planner_report.progress(Console(stderr=True), Path(args.out)),
        )
        console.print(planner_report.table(rows))
        console.print(planner_report.targets(rows))
        for path in planner_report.save(rows, Path(args.out)):
            console.print(f"Written: {path}", markup=False)
        return EXIT_OK
    if args.bench_command == "trees":
        from lingua_bt.bench import trees_report

        return trees_report.run(console, Path(args.out), quick=args.quick, repeats=args.repeat)
    if args.bench_command == "veil":
        from lingua_bt.bench import veil

        data = Path(args.data) if args.data else None
        gold = Path(args.gold) if args.gold else None
        parser = language_parser(args.set)
        if args.golden_diff or args.golden_update:
            from lingua_bt.bench import veil_golden

            if args.limit:
                raise UsageError("--limit does not apply to the golden: it covers every sentence.")
            if args.golden_update and args.set:
                raise UsageError(
                    "--set does not apply to --golden-update: the golden is written "
                    "with the packaged settings."
                )
            gold = gold or veil.default_gold_dir()
            veil.check_gold_dir(gold)
            data = data or veil.default_data_dir()
            if args.golden_update:
                return veil_golden.update(console, data, gold)
            return veil_golden.diff(console, data, gold, parser)
        return veil.run(
            console, data, Path(args.out), args.limit, args.seed, gold, parser, args.set
        )
    if args.bench_command == "household":
        from lingua_bt.bench import household

        data = Path(args.data) if args.data else None
        return household.run(console, data, Path(args.out), args.limit, args.seed, args.jobs)
    if args.bench_command == "soak":
        from lingua_bt.interfaces.web import soak

        return soak.run(args, console)
    raise UsageError(f"lingua bench: unknown benchmark {args.bench_command!r}")


def cmd_export(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.interfaces import interop_cli

    return interop_cli.run_export(args, console)


def cmd_import(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.interfaces import interop_cli

    return interop_cli.run_import(args, console)


def cmd_methods(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.interfaces import methods_cli

    return methods_cli.run(args, console)


COMMANDS = {
    "methods": cmd_methods,
    "export": cmd_export,
    "import": cmd_import,
    "bench": cmd_bench,
    "parse": cmd_parse,
    "run": cmd_run,
    "chat": cmd_chat,
    "demo": cmd_demo,
    "serve": cmd_serve,
}


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
