"""The ``lingua`` command line: every command's arguments, declared with argparse alone.

Every ``lingua`` run builds this whole parser before it knows the command, so this module imports
nothing of the library beyond the option types (``options``): a command's own modules are imported
by ``cli`` when that command runs (start-up time: ``tests/cli/test_imports.py``).
"""

from __future__ import annotations

import argparse

from lingua_bt import __version__
from lingua_bt.interfaces.options import CommandParser, int_in, positive_seconds, rate, shared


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


def bench_output(cmd: argparse.ArgumentParser, help: str) -> None:
    """A benchmark's ``--out DIR``: every benchmark writes into ./bench-results unless told."""
    cmd.add_argument("--out", metavar="DIR", default="bench-results", help=help)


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
    goal = sub.add_parser("goal", help="the goal a request asks for, in the domain's terms")
    goal.add_argument("text", nargs="*", help="the request")
    goal.add_argument("--domain", default="cafe", help="a robot that takes goals (default cafe)")
    goal.add_argument(
        "--jsonl",
        metavar="FILE",
        help="one request per line of FILE ('-' for stdin), one JSON object per line",
    )
    settings(goal)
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
    bench_output(
        planner, "where to write planner.csv and planner_growth.png (default ./bench-results)"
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
    bench_output(trees, "where to write trees.csv and trees.png (default ./bench-results)")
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
    bench_output(veil, "where to write the CSVs and the chart (default ./bench-results)")
    veil.add_argument("--limit", type=int_in(1), help="a random sample of N sentences")
    veil.add_argument("--seed", type=int_in(0), default=0, help="seed of the sample (default 0)")
    veil.add_argument(
        "--jobs",
        type=int_in(1, 64),
        default=1,
        metavar="N",
        help="parse in N worker processes (default 1; the outcomes are the same)",
    )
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
    bench_output(household, "where to write the CSV, JSONL and chart (default ./bench-results)")
    settings(veil)
    _cafe(benches)
    _soak(benches)
    _coldstart(benches)
    _methods(sub)
    _interop(sub)
    return p


def _cafe(benches: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    cafe = benches.add_parser("cafe", help="café requests to goals: held-out first, then dev")
    cafe.add_argument(
        "--data", metavar="DIR", help="the café description (default ../shared/data/cafe)"
    )
    cafe.add_argument(
        "--gold",
        metavar="DIR",
        help="folder of dev.jsonl / heldout.jsonl (default benchmarks/cafe)",
    )
    bench_output(cafe, "where to write CSVs")
    cafe.add_argument("--no-exec", action="store_true", help="score the goals only, run nothing")
    settings(cafe)


def _soak(benches: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    soak = benches.add_parser("soak", help="a long served session, then the server under load")
    soak.add_argument("--turns", type=int_in(100, 100_000), default=5000, help="(default 5000)")
    soak.add_argument("--viewers", type=int_in(0, 200), default=50, help="SSE viewers (50)")
    soak.add_argument("--pollers", type=int_in(0, 300), default=200, help="polling clients (200)")
    soak.add_argument("--chatters", type=int_in(0, 300), default=200, help="chatting clients (200)")
    soak.add_argument(
        "--seconds", type=int_in(3, 600), default=20, help="length of each load phase (20)"
    )
    soak.add_argument("--rate", type=rate, default=20.0, help="target tick rate (20)")
    soak.add_argument("--quick", action="store_true", help="1,000 turns, 6 s phases")
    bench_output(soak, "where to write soak.csv")


def _coldstart(benches: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    cold = benches.add_parser(
        "coldstart", help="fresh `lingua` processes: start-up time and what each command imports"
    )
    cold.add_argument(
        "--repeat", type=int_in(1, 100), default=7, help="fresh processes per row (default 7)"
    )
    bench_output(cold, "where to write coldstart.csv")


def _methods(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """``--methods`` is accepted before the action and after it (``lingua methods list
    --methods DIR`` and ``lingua methods --methods DIR list`` mean the same)."""
    cmd = shared(
        sub.add_parser("methods", help="list, show, forget, export or import learned methods"),
        "methods",
    )
    action = cmd.add_subparsers(dest="action", required=True, parser_class=type(cmd))
    shared(action.add_parser("list", help="one row per method"), "methods")
    for name, help_text, arg in [
        ("show", "a method's file and its steps in words", "name"),
        ("forget", "delete a method's file (it is kept in the history)", "name"),
        ("export", "copy every method file to DIR", "dir"),
        ("import", "add the method files of DIR", "dir"),
    ]:
        shared(action.add_parser(name, help=help_text), "methods").add_argument(arg)


def _interop(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    export = sub.add_parser(
        "export",
        help="a method, an instruction or the library as BehaviorTree.CPP v4 XML; or PDDL",
    )
    export.add_argument("text", nargs="*", help="an instruction to export as the Main tree")
    export.add_argument(
        "--format",
        choices=("btcpp", "pddl"),
        default="btcpp",
        help="BT.CPP v4 XML (default), or PDDL: the methods as a domain, a problem for --goal",
    )
    export.add_argument("--method", metavar="NAME", help="one method (with all it calls)")
    export.add_argument("--library", action="store_true", help="every method, in one file")
    export.add_argument(
        "-o",
        "--output",
        metavar="FILE|DIR",
        help="write here (default stdout); PDDL: a folder for domain.pddl and problem.pddl, or "
        "X.pddl for the domain with X-problem.pddl beside it",
    )
    pddl = export.add_argument_group("PDDL")
    pddl.add_argument(
        "--goal",
        action="append",
        default=[],
        metavar="ATOMS",
        help='the problem\'s goal, e.g. "in(block_1, bin); not open(gripper)" (object ids)',
    )
    pddl.add_argument(
        "--world",
        metavar="SCRIPT",
        help="play this dialogue script first: the problem starts from the world it leaves, "
        "and what it teaches is in the domain (nothing is saved)",
    )
    pddl.add_argument(
        "--strips",
        action="store_true",
        help="compile negative preconditions and conditional effects away, for STRIPS-only "
        "planners (pyperplan)",
    )
    _robot(export)
    export.add_argument("--env", metavar="NAME|PATH", help="the household's home (PDDL)")
    imp = sub.add_parser("import", help="the methods of a BehaviorTree.CPP v4 (Groot2) file")
    imp.add_argument("file", help="the .xml file")
    imp.add_argument("--dry-run", action="store_true", help="check the file, save nothing")
    _robot(imp)


def _robot(cmd: argparse.ArgumentParser) -> None:
    cmd.add_argument("--domain", default="tabletop", help="simulated robot (default tabletop)")
    cmd.add_argument(
        "--methods",
        metavar="DIR",
        help="methods directory (default $LINGUA_METHODS or the user data directory)",
    )
