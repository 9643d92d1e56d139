"""The ``lingua`` command: a thin layer over the library.

Exit codes: 0 success (for ``run``: the script ran to its end, whatever the robot did); 1 the input
was not understood (``parse``); 2 a usage error (bad option, missing file, unknown domain). Errors
are one clear line on stderr, never a traceback.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import Console

from lingua_bt import __version__
from lingua_bt.errors import LinguaError, UsageError
from lingua_bt.interfaces.transcript import print_line

if TYPE_CHECKING:
    from lingua_bt.language.parser import Parser

EXIT_OK, EXIT_NOT_UNDERSTOOD, EXIT_USAGE = 0, 1, 2


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        raise UsageError(f"{message} (see '{self.prog} --help')")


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
    p = _Parser(prog="lingua", description="Teach a robot new tasks in plain English.")
    p.add_argument("--version", action="version", version=f"lingua-bt {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    parse = sub.add_parser("parse", help="parse an instruction and print its tree")
    parse.add_argument("text", nargs="*", help="the instruction")
    parse.add_argument("--json", action="store_true", help="print the frame as JSON")
    settings(parse)
    parse.add_argument(
        "--jsonl",
        metavar="FILE",
        help="parse one utterance per line of FILE ('-' for stdin), print one JSON object per line",
    )

    def robot(cmd: argparse.ArgumentParser) -> None:
        cmd.add_argument("--domain", default="tabletop", help="simulated robot (default tabletop)")
        cmd.add_argument("--env", metavar="NAME|PATH", help=ENV_HELP)
        cmd.add_argument(
            "--methods",
            metavar="DIR",
            help="methods directory (default $LINGUA_METHODS or the user data directory)",
        )
        cmd.add_argument("--show-tree", action="store_true", help="print the tree after each turn")
        cmd.add_argument(
            "--max-ticks", type=int, default=20_000, help="tick budget per turn (default 20000)"
        )

    chat = sub.add_parser("chat", help="talk to a simulated robot")
    robot(chat)
    run = sub.add_parser("run", help="play a dialogue script")
    robot(run)
    run.add_argument("script", help="script file (one turn per line)")
    run.add_argument("--state-json", metavar="FILE", help="write the final world state here")
    run.add_argument(
        "--btlog",
        metavar="FILE",
        help="also replay the script on BehaviorTree.CPP and record a Groot2 .btlog of it",
    )
    run.add_argument(
        "--quiet", action="store_true", help="no 'Done: ...' after each job (failures are said)"
    )
    demo = sub.add_parser("demo", help="the tabletop robot sorting blocks")
    demo.add_argument(
        "--methods",
        metavar="DIR",
        help="methods directory (default: a fresh, "
        "empty temporary one, so the whole lesson is played)",
    )
    demo.add_argument("--show-tree", action="store_true")
    serve = sub.add_parser("serve", help="live web viewer: talk to the robot, watch its tree")
    serve.add_argument("--domain", default="tabletop", help="simulated robot (default tabletop)")
    serve.add_argument("--env", metavar="NAME|PATH", help=ENV_HELP)
    serve.add_argument(
        "--methods",
        metavar="DIR",
        help="methods directory (default $LINGUA_METHODS or the user data directory)",
    )
    serve.add_argument(
        "--host",
        default="127.0.0.1",
        help="address to listen on (default 127.0.0.1: this machine only)",
    )
    serve.add_argument("--port", type=int, default=8000, help="port (default 8000; 0: any free)")
    serve.add_argument("--rate", type=float, default=20.0, help="ticks per second (default 20)")
    bench = sub.add_parser("bench", help="benchmarks (print a table, write CSV)")
    benches = bench.add_subparsers(dest="bench_command", required=True, parser_class=_Parser)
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
    planner.add_argument("--repeat", type=int, default=3, help="runs per problem (default 3)")
    planner.add_argument(
        "--no-compare", action="store_true", help="skip Fast Downward and pyperplan"
    )
    planner.add_argument(
        "--timeout",
        type=float,
        default=120.0,
        help="seconds another planner may take on one problem (default 120)",
    )
    veil = benches.add_parser("veil", help="the language stage on VEIL-500, beside the original")
    veil.add_argument(
        "--data", metavar="DIR", help="VEIL-500 folder (default ../shared/data/veil500)"
    )
    veil.add_argument(
        "--out",
        metavar="DIR",
        default="bench-results",
        help="where to write the CSVs and the chart (default ./bench-results)",
    )
    veil.add_argument(
        "--gold",
        metavar="DIR",
        help="folder of the hand-annotated gold sets (default benchmarks/veil of the checkout)",
    )
    veil.add_argument("--limit", type=int, help="a random sample of N sentences")
    veil.add_argument("--seed", type=int, default=0, help="seed of the sample (default 0)")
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
    household.add_argument("--limit", type=int, help="a random sample of N interactions")
    household.add_argument("--seed", type=int, default=0, help="seed of the sample (default 0)")
    household.add_argument("--jobs", type=int, default=1, help="worker processes (default 1)")
    household.add_argument(
        "--out",
        metavar="DIR",
        default="bench-results",
        help="where to write the CSV, JSONL and chart (default ./bench-results)",
    )
    settings(veil)
    from lingua_bt.interfaces import interop_cli, methods_cli

    methods_cli.add_parser(sub)
    interop_cli.add_parsers(sub)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    # piped output (files, CI logs) gets wide lines rather than rich's 80-column default
    console = Console(highlight=False, width=None if sys.stdout.isatty() else 160)
    try:
        args = build_parser().parse_args(argv)
        return COMMANDS[args.command](args, console)
    except LinguaError as err:
        print(f"lingua: {err.message}", file=sys.stderr)  # one line, never wrapped
        return EXIT_USAGE
    except KeyboardInterrupt:
        return 130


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
    try:
        return open(path, encoding="utf-8", errors="replace")
    except OSError as err:
        raise UsageError(f"can't read {path}: {err.strerror}") from None


def _session(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    from lingua_bt.dialogue.session import Session
    from lingua_bt.domains import make_domain
    from lingua_bt.memory.store import default_methods_dir

    methods = Path(args.methods) if args.methods else default_methods_dir()
    return Session.open(make_domain(args.domain, args.env), methods)


def cmd_run(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.dialogue.script import read_script, run_script

    script = _open(args.script)
    if args.btlog:
        return _run_with_btlog(args, console, list(read_script(script)))
    session = _session(args)
    for line in run_script(session, read_script(script), args.max_ticks, quiet=args.quiet):
        print_line(console, line)
        if args.show_tree and line.speaker == "H":
            console.print(session.tree_text(), markup=False)
    _state_json(args, session)
    return EXIT_OK


def _state_json(args: argparse.Namespace, session) -> None:  # type: ignore[no-untyped-def]
    if args.state_json:
        Path(args.state_json).write_text(json.dumps(session.domain.state(), indent=1) + "\n")


def _run_with_btlog(args: argparse.Namespace, console: Console, turns: list) -> int:  # type: ignore[type-arg]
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
    _state_json(args, session)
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
    from lingua_bt.dialogue.script import read_script, run_script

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
            text = console.input("[bold cyan]H:[/] ").strip()
        except EOFError:
            console.print()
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

    return run_demo(console, Path(args.methods) if args.methods else None, args.show_tree)


def cmd_serve(args: argparse.Namespace, console: Console) -> int:
    try:
        from lingua_bt.interfaces.web.app import serve
    except ImportError as err:
        raise UsageError(
            f"lingua serve needs the web extra ({err.name} is missing): "
            "pip install 'lingua-bt[web]'"
        ) from None
    if not 0 <= args.port <= 65535:
        raise UsageError(f"lingua serve: bad port {args.port}")
    if not 0 < args.rate <= 1000:
        raise UsageError("lingua serve: --rate must be between 0 and 1000 ticks per second")
    session = _session(args)
    shown = f"[{args.host}]" if ":" in args.host else args.host
    console.print(
        f"[bold]lingua serve[/] — {session.domain.description}: "
        f"http://{shown}:{args.port}/  (Ctrl-C to stop)",
        highlight=False,
    )
    serve(session, host=args.host, port=args.port, rate_hz=args.rate)
    return EXIT_OK


def cmd_bench(args: argparse.Namespace, console: Console) -> int:
    if args.bench_command == "planner":
        from lingua_bt.bench import planner, planner_report

        rows = planner.run(
            quick=args.quick,
            repeat=max(1, args.repeat),
            compare=not args.no_compare,
            timeout=max(1.0, args.timeout),
            progress=planner_report.progress(Console(stderr=True), Path(args.out)),
        )
        console.print(planner_report.table(rows))
        console.print(planner_report.targets(rows))
        for path in planner_report.save(rows, Path(args.out)):
            console.print(f"Written: {path}", markup=False)
        return EXIT_OK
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

        if args.jobs < 1 or (args.limit is not None and args.limit < 1):
            raise UsageError("lingua bench household: --jobs and --limit must be at least 1")
        data = Path(args.data) if args.data else None
        return household.run(console, data, Path(args.out), args.limit, args.seed, args.jobs)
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
