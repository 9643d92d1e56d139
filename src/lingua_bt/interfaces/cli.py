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

from rich.console import Console

from lingua_bt import __version__
from lingua_bt.errors import LinguaError, UsageError
from lingua_bt.interfaces.transcript import print_line

EXIT_OK, EXIT_NOT_UNDERSTOOD, EXIT_USAGE = 0, 1, 2


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        raise UsageError(f"{message} (see '{self.prog} --help')")


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="lingua", description="Teach a robot new tasks in plain English.")
    p.add_argument("--version", action="version", version=f"lingua-bt {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    parse = sub.add_parser("parse", help="parse an instruction and print its tree")
    parse.add_argument("text", nargs="*", help="the instruction")
    parse.add_argument("--json", action="store_true", help="print the frame as JSON")
    parse.add_argument(
        "--jsonl",
        metavar="FILE",
        help="parse one utterance per line of FILE ('-' for stdin), print one JSON object per line",
    )

    def robot(cmd: argparse.ArgumentParser) -> None:
        cmd.add_argument("--domain", default="tabletop", help="simulated robot (default tabletop)")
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
    veil.add_argument("--limit", type=int, help="a random sample of N sentences")
    veil.add_argument("--seed", type=int, default=0, help="seed of the sample (default 0)")
    from lingua_bt.interfaces import methods_cli

    methods_cli.add_parser(sub)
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

    if args.jsonl:
        source = sys.stdin if args.jsonl == "-" else _open(args.jsonl)
        for line in source:
            print(json.dumps(parse_json(line.rstrip("\n")), ensure_ascii=False), flush=False)
        return EXIT_OK
    if not args.text:
        raise UsageError('lingua parse: give an instruction, e.g. lingua parse "pick up the block"')
    out = parse_json(" ".join(args.text))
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
    return Session.open(make_domain(args.domain), methods)


def cmd_run(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.dialogue.script import read_script, run_script

    script = _open(args.script)
    session = _session(args)
    for line in run_script(session, read_script(script), args.max_ticks):
        print_line(console, line)
        if args.show_tree and line.speaker == "H":
            console.print(session.tree_text(), markup=False)
    if args.state_json:
        Path(args.state_json).write_text(json.dumps(session.domain.state(), indent=1) + "\n")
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
        return veil.run(console, data, Path(args.out), args.limit, args.seed)
    raise UsageError(f"lingua bench: unknown benchmark {args.bench_command!r}")


def cmd_methods(args: argparse.Namespace, console: Console) -> int:
    from lingua_bt.interfaces import methods_cli

    return methods_cli.run(args, console)


COMMANDS = {
    "methods": cmd_methods,
    "bench": cmd_bench,
    "parse": cmd_parse,
    "run": cmd_run,
    "chat": cmd_chat,
    "demo": cmd_demo,
    "serve": cmd_serve,
}


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
