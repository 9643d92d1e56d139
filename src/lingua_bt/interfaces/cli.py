"""The ``lingua`` command: a thin layer over the library.

Exit codes: 0 success (for ``run``: the script ran to its end, whatever the robot did); 1 the input
was not understood (``parse``); 2 a usage error (bad option, missing file, unknown domain, a bad
script line, a disk that refuses a write); 70 an internal error (a bug, reported in one line); 141
the reader of our output went away (``| head``). Errors are one clear line on stderr, never a
traceback.

Start-up time counts (``lingua parse`` is run once per instruction by scripts): the argument
parser (``arguments``) is argparse alone, and each command imports what it needs when it runs, so
``lingua --version`` loads no library stage and ``lingua parse`` only the language stage and the
tree compiler, never the session, the planner, the web stack or rich (``tests/cli/test_imports.py``
checks it; ``lingua bench coldstart`` times it).
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import json
import logging
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from lingua_bt.errors import LinguaError, UsageError
from lingua_bt.interfaces.arguments import build_parser
from lingua_bt.interfaces.options import fill_defaults

if TYPE_CHECKING:
    from rich.console import Console

    from lingua_bt.language.parser import Parser

EXIT_OK, EXIT_NOT_UNDERSTOOD, EXIT_USAGE = 0, 1, 2
EXIT_INTERNAL = 70  # a bug (sysexits' EX_SOFTWARE), reported in one line
EXIT_BROKEN_PIPE = 141  # what a shell reports for a writer whose reader went away
CHAT_QUIT = frozenset({"quit", "exit", "bye", "goodbye", "quit the chat"})  # end `lingua chat`


def language_parser(overrides: Sequence[str]) -> Parser | None:
    """A parser with the ``--set`` overrides (None: the default parser)."""
    if not overrides:
        return None
    from lingua_bt.language.config import load_config
    from lingua_bt.language.parser import Parser

    return Parser(config=load_config(overrides))


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    return fill_defaults(build_parser().parse_args(argv))


def main(argv: Sequence[str] | None = None) -> int:
    _tolerant_streams()
    try:
        args = parse_args(argv)
        return COMMANDS[args.command](args)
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


def terminal(stderr: bool = False) -> Console:
    """The rich console of the commands that talk to a person (``parse`` prints plain lines)."""
    from rich.console import Console

    if stderr:
        return Console(stderr=True)
    # piped output (files, CI logs) gets wide lines rather than rich's 80-column default
    return Console(highlight=False, width=None if sys.stdout.isatty() else 160)


# --- commands ---------------------------------------------------------------------------------
def cmd_parse(args: argparse.Namespace) -> int:
    from lingua_bt.language.parser import default_parser
    from lingua_bt.pipeline import parse_json, utterance_notation

    parser = language_parser(args.set)
    if args.jsonl:
        source = sys.stdin if args.jsonl == "-" else _open(args.jsonl)
        for line in source:
            out = parse_json(line.rstrip("\n"), parser=parser)
            print(json.dumps(out, ensure_ascii=False), flush=False)
        return EXIT_OK
    if not args.text:
        raise UsageError('lingua parse: give an instruction, e.g. lingua parse "pick up the block"')
    text = " ".join(args.text)
    if args.json:
        out = parse_json(text, parser=parser)
        print(json.dumps(out, ensure_ascii=False))
        return EXIT_OK if out["ok"] else EXIT_NOT_UNDERSTOOD
    result = (parser or default_parser()).parse(text)
    if result.error is not None or result.frame is None:
        print(
            result.error.message if result.error else "Sorry, I did not understand that.",
            file=sys.stderr,
        )
        return EXIT_NOT_UNDERSTOOD
    print(utterance_notation(result))  # plain print: never wrapped
    return EXIT_OK


def cmd_goal(args: argparse.Namespace) -> int:
    from lingua_bt.dialogue.requests import GoalReader
    from lingua_bt.domains import make_domain
    from lingua_bt.goals.derive import GoalContext
    from lingua_bt.language.parser import default_parser
    from lingua_bt.memory.registry import MethodRegistry

    domain = make_domain(args.domain)
    if domain.goal_vocabulary() is None:
        raise UsageError(f"lingua goal: the {args.domain} robot takes instructions, not goals.")
    reader = GoalReader(
        domain, MethodRegistry(domain.primitives()), language_parser(args.set) or default_parser()
    )
    if args.jsonl:
        source = sys.stdin if args.jsonl == "-" else _open(args.jsonl)
        for line in source:
            out = reader.read(line.rstrip("\n"), GoalContext()).to_dict()
            print(json.dumps(out, ensure_ascii=False))
        return EXIT_OK
    if not args.text:
        raise UsageError('lingua goal: give a request, e.g. lingua goal "a coffee for table 2"')
    result = reader.read(" ".join(args.text), GoalContext())
    if result.ok:
        print(result.goal)
    else:
        assert result.error is not None
        print(result.error.message, file=sys.stderr)
    return EXIT_OK if result.ok else EXIT_NOT_UNDERSTOOD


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
    session = Session(make_domain(args.domain, args.env), store)
    # The process now lives to tick (chat, run, serve): what start-up made (modules, grammar,
    # domain, some 60,000 objects) is moved out of the collector's generations, so a full
    # collection during a tick does not walk it (measured under load: 26-90 ms of CPU unfrozen,
    # under 0.1 ms frozen). Only here, at process level: library code never freezes.
    gc.freeze()
    return session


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


def cmd_run(args: argparse.Namespace) -> int:
    from lingua_bt.dialogue.script import Turn, close, read_script, run_script
    from lingua_bt.interfaces.transcript import print_line

    console = terminal()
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
    from lingua_bt.interfaces.transcript import print_line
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


def cmd_chat(args: argparse.Namespace) -> int:
    from lingua_bt.dialogue.script import close, read_script, run_script
    from lingua_bt.interfaces.transcript import print_line
    from lingua_bt.text import clean_text

    console = terminal()
    session = _session(args)
    console.print(
        f"[bold]lingua chat[/] — {session.domain.description}. "
        "Type an instruction; @directives work too; 'help' says what I can do; "
        "'quit' or Ctrl-D ends the chat."
    )
    for line in session.transcript:
        print_line(console, line)
    piped = not sys.stdin.isatty()
    while True:
        try:
            text = clean_text(console.input("[bold cyan]H:[/] "))
        except EOFError:
            console.print()
            break
        if piped:
            console.print(text, markup=False)  # echo what was read, so the transcript reads well
        if " ".join(text.lower().strip(" .!").split()) in CHAT_QUIT:
            break  # the chat's own word, never a verb to learn or a step of a lesson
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
    for line in close(session):
        print_line(console, line)
    _warn_unsaved(session)
    return EXIT_OK


def cmd_demo(args: argparse.Namespace) -> int:
    from lingua_bt.interfaces.demo import run_demo

    methods = Path(args.methods) if args.methods else None
    return run_demo(terminal(), methods, args.show_tree, args.max_ticks)


def cmd_serve(args: argparse.Namespace) -> int:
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
    terminal().print(
        f"[bold]lingua serve[/] — {session.domain.description}: "
        f"http://{shown}:{args.port}/{query}  (Ctrl-C to stop)",
        highlight=False,
        markup=True,
    )
    for warning in exposure.warnings():
        print(f"lingua serve: WARNING: {warning}", file=sys.stderr)
    serve(session, host=args.host, port=args.port, rate_hz=args.rate, exposure=exposure)
    return EXIT_OK


def cmd_bench(args: argparse.Namespace) -> int:
    console = terminal()
    if args.bench_command == "planner":
        from lingua_bt.bench import planner, planner_report

        rows = planner.run(
            quick=args.quick,
            repeat=args.repeat,
            compare=not args.no_compare,
            timeout=max(1.0, args.timeout),
            progress=planner_report.progress(terminal(stderr=True), Path(args.out)),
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
                return veil_golden.update(console, data, gold, args.jobs)
            return veil_golden.diff(console, data, gold, parser, args.jobs, args.set)
        return veil.run(
            console, data, Path(args.out), args.limit, args.seed, gold, parser, args.set, args.jobs
        )
    if args.bench_command == "household":
        from lingua_bt.bench import household

        data = Path(args.data) if args.data else None
        return household.run(console, data, Path(args.out), args.limit, args.seed, args.jobs)
    if args.bench_command == "soak":
        from lingua_bt.interfaces.web import soak

        return soak.run(args, console)
    if args.bench_command == "cafe":
        from lingua_bt.bench import cafe

        return cafe.run(
            console,
            Path(args.data) if args.data else None,
            Path(args.gold) if args.gold else None,
            Path(args.out),
            executing=not args.no_exec,
            parser=language_parser(args.set),
        )
    if args.bench_command == "coldstart":
        from lingua_bt.bench import coldstart

        return coldstart.run(console, Path(args.out), args.repeat)
    raise UsageError(f"lingua bench: unknown benchmark {args.bench_command!r}")


def cmd_export(args: argparse.Namespace) -> int:
    from lingua_bt.interfaces import interop_cli

    return interop_cli.run_export(args, terminal())


def cmd_import(args: argparse.Namespace) -> int:
    from lingua_bt.interfaces import interop_cli

    return interop_cli.run_import(args, terminal())


def cmd_methods(args: argparse.Namespace) -> int:
    from lingua_bt.interfaces import methods_cli

    return methods_cli.run(args, terminal())


COMMANDS = {
    "methods": cmd_methods,
    "export": cmd_export,
    "import": cmd_import,
    "bench": cmd_bench,
    "parse": cmd_parse,
    "goal": cmd_goal,
    "run": cmd_run,
    "chat": cmd_chat,
    "demo": cmd_demo,
    "serve": cmd_serve,
}


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
