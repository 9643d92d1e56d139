"""``lingua bench household``: every VEIL-500 interaction carried out in its own home.

Each of the 649 interactions runs in a fresh household domain of its environment, its sentences
in order to one Session (so context and pronouns carry across sentences); each sentence is ticked
until the robot is idle, within ``MAX_TICKS``. Nobody answers: a "which one?" question is answered
"any of them" (the first candidate is chosen, and the report says so), a lesson request ("How do I
...?") is an outcome and is dropped. Per sentence, the outcome is *executed* (its tree ticked to
SUCCESS), *failed* with a reason class, or *not a command*; per interaction, whether the
objective's goal conditions (``household_goals``) hold at the end, and whether they held already
at the start (then reaching them says nothing). ``replay`` runs the 57 human controller sequences
in every home that has their objects, with the robot's nearness (what is within reach of where it
stands) and with the corpus simulator's (the robot stays near every place it moved to: the
sequences were recorded with it).

Writes ``household_sentences.csv``, ``household_interactions.jsonl``, ``household_replay.csv``,
``household_summary.csv`` and ``household_outcomes.png`` (``household_report``).
"""

from __future__ import annotations

import csv
import gc
import random
import re
import time
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.bench import household_report as report
from lingua_bt.bench.household_goals import objectives, reached
from lingua_bt.bench.household_planning import compare
from lingua_bt.bench.veil import load_corpus
from lingua_bt.dialogue.scoring import WorldScorer
from lingua_bt.dialogue.session import Line, Session
from lingua_bt.domains.household import Household
from lingua_bt.domains.household.fast_downward import HybridPlanner
from lingua_bt.domains.household.loader import default_data_dir
from lingua_bt.domains.household.world import REACH_NEARNESS, VISITED_NEARNESS
from lingua_bt.errors import UsageError
from lingua_bt.language.parser import ParseContext, Parser
from lingua_bt.trees.compiler import is_program
from lingua_bt.trees.disambiguate import Disambiguate
from lingua_bt.trees.learning import LearnMethod

MAX_TICKS = 1200  # per sentence: 600 s of simulated time
SEPARATOR = "Change-Of-Segment"
# "There is no pot on the stove; I'll use the kettle.", "There are no books on the floor..."
ELSEWHERE = tuple(messages.not_there("X", many=m).split("X")[0] for m in (False, True))


@dataclass
class SentenceResult:
    sample_id: int
    sentence_id: int
    sentence: str
    valid: bool
    outcome: str  # executed | failed | not a command
    reason: str = ""  # the reason class of a failure
    detail: str = ""  # what the robot said, or the failed action
    ms: float = 0.0  # wall time: parsing, planning and ticking
    plan_ms: float = 0.0  # of which searching for plans
    ticks: int = 0
    chose: str = ""  # "any of them" answers: what the robot took
    elsewhere: bool = False  # a thing was not where the sentence said: the robot used another
    tasks: list[str] = field(default_factory=list)  # the task labels the sentence uses
    known: list[bool] = field(default_factory=list)  # ... each with a method at the start


@dataclass
class InteractionResult:
    sample_id: int
    environment: str
    objective: int
    objective_name: str
    reached: bool
    reached_at_start: bool
    sentences: list[SentenceResult] = field(default_factory=list)
    final_state: dict[str, Any] = field(default_factory=dict)
    seconds: float = 0.0


# --- one sentence ---------------------------------------------------------------------------------
def classify(message: str, action_failed: bool) -> str:
    """The reason class of a failed job, from what the robot said and what failed."""
    if action_failed:
        return "action failed"
    if messages.is_never_changes(message):  # "the coffee is not available, and nothing ..."
        return "plan not found"
    probes = {
        "nothing matches": [
            messages.cannot_see("X").split(" a X")[0],  # "a" or "an"
            messages.too_few("X", 0, 1).split("X")[0][:12],
            messages.dont_know_referent("X").split("X")[0],
        ],
        "plan not found": [messages.cannot_achieve("X", "").split("X")[0]],
        "refused": [messages.told_not_to("X").split("X")[0]],
        "unknown verb": [messages.unknown_task("X").split("X")[0]],
    }
    for reason, prefixes in probes.items():
        if any(message.startswith(p) for p in prefixes if p):
            return reason
    return "other"


class Player:
    """Plays sentences to one session, answering for nobody."""

    def __init__(self, session: Session, domain: Household, max_ticks: int = MAX_TICKS) -> None:
        self.session, self.domain, self.max_ticks = session, domain, max_ticks
        self.planning = 0.0  # seconds the repairs of the sentence being played took
        session.runtime.hooks["planned"] = self._planned
        self.finished: list[tuple[py_trees.behaviour.Behaviour, Status]] = []
        original = session.root.on_finish

        def on_finish(job: py_trees.behaviour.Behaviour, status: Status) -> None:
            self.finished.append((job, status))
            if original is not None:
                original(job, status)

        session.root.on_finish = on_finish

    def _planned(self, result: Any, seconds: float) -> None:
        self.planning += seconds

    def play(self, sample: int, index: int, text: str, valid: bool) -> SentenceResult:
        s, d = self.session, self.domain
        result = SentenceResult(sample, index, text, valid, "failed")
        start = time.perf_counter()
        s.transcript.append(Line("H", text))
        said_from = len(s.transcript)
        context = ParseContext(topic=s.current_topic(), scorer=WorldScorer(s.methods, d.kb))
        parsed = s.parser.parse(text, context)
        if parsed.frame is None:
            assert parsed.error is not None
            result.reason = (
                "unknown word" if parsed.error.kind == "UnknownWord" else "not understood"
            )
            result.detail = parsed.error.message
            result.ms = (time.perf_counter() - start) * 1000
            return result
        for node in f.walk(parsed.frame):
            if isinstance(node, f.Task):
                result.tasks.append(node.name)
                result.known.append(node.name in s.methods)
        if not is_program(parsed.frame):
            s.respond(parsed.frame)
            result.outcome, result.detail = "not a command", parsed.frame.type
            result.ms = (time.perf_counter() - start) * 1000
            return result
        self.finished.clear()
        self.planning = 0.0
        failures_from = len(d.failures)
        s.respond(parsed.frame)
        lesson = ""
        while result.ticks < self.max_ticks:
            s.tick()
            result.ticks += 1
            top = s.listeners[-1] if s.listeners else None
            if isinstance(top, Disambiguate) and top.waiting_for_person:
                picks = tuple(top.candidates[: top.wanted])  # "any of them": the first ones
                result.chose += ("; " if result.chose else "") + f"{top.grounding.noun}: "
                result.chose += ",".join(picks)
                s.respond(f.Ref(picks, d.kb[picks[0]].describe()))
            elif isinstance(top, LearnMethod) and top.waiting_for_person:
                lesson = top.label
                s.respond(f.Cancel())
            if s.root.idle and not s.awaiting and not s.inbox:
                break
        result.plan_ms = self.planning * 1000
        said = [line.text for line in s.transcript[said_from:] if line.speaker == "R"]
        result.elsewhere = any(line.startswith(ELSEWHERE) for line in said)
        result.detail = " | ".join(said)[:300]
        failed = [job for job, status in self.finished if status == Status.FAILURE]
        if lesson:
            known = lesson in s.methods
            result.reason = "no method for these things" if known else "unknown verb"
        elif result.ticks >= self.max_ticks and not s.root.idle:
            result.reason = "budget"
            s.cancel_all()
        elif failed:
            why = str(failed[0].feedback_message or "")
            result.reason = classify(why, len(d.failures) > failures_from)
            if len(d.failures) > failures_from:
                result.detail = d.failures[failures_from][:300]
        elif any(getattr(j, "waiting", False) for j in s.root.children):
            result.reason = "waiting"
        else:
            result.outcome = "executed"
        result.ms = (time.perf_counter() - start) * 1000
        return result


# --- one interaction ----------------------------------------------------------------------------
@dataclass(frozen=True)
class Interaction:
    sample_id: int
    environment: str
    objective: int
    sentences: tuple[tuple[int, str, bool], ...]


def run_interaction(
    interaction: Interaction,
    data: Path,
    planner: HybridPlanner | None = None,
    parser: Parser | None = None,
) -> InteractionResult:
    """One interaction in a fresh home; ``planner`` may be one that already planned in this home
    (its caches are keyed on what it read, so an answer found in another session of the same home
    is reused only where it still holds), ``parser`` one that parsed before (it keeps nothing of
    what it read)."""
    started = time.perf_counter()
    domain = Household(env=interaction.environment, data=data)
    at_start = reached(domain, interaction.objective)
    session = Session(domain, parser=parser) if parser is not None else Session(domain)
    if planner is not None:
        session.runtime.hooks["planner"] = planner
    player = Player(session, domain)
    results = [player.play(interaction.sample_id, i, t, v) for i, t, v in interaction.sentences]
    return InteractionResult(
        interaction.sample_id,
        interaction.environment,
        interaction.objective,
        objectives()[interaction.objective].name,
        reached(domain, interaction.objective),
        at_start,
        results,
        domain.state(),
        time.perf_counter() - started,
    )


def run_home(interactions: list[Interaction], data: str) -> list[InteractionResult]:
    """The interactions of one home, one after another, with one planner (as one robot living
    there would keep it)."""
    planner = HybridPlanner()  # what Household.planner gives each session
    parser = Parser()
    if interactions:  # start-up: the lexicon, the grammar and the household's vocabulary
        parser.parse("take the cup")
        Household(env=interactions[0].environment, data=Path(data))
    # then, as ``lingua serve`` does once started, what start-up made is moved out of the
    # collector's generations, so a full collection during a tick (or a repair) does not walk it
    gc.collect()
    gc.freeze()
    return [run_interaction(i, Path(data), planner, parser) for i in interactions]


def load_interactions(data: Path) -> list[Interaction]:
    scenarios = data / "scenarios.csv"
    if not scenarios.is_file():
        raise UsageError(f"No VEIL-500 scenarios at {data} (expected scenarios.csv); use --data.")
    by_sample: dict[int, list[tuple[int, str, bool]]] = {}
    for s in load_corpus(data):
        by_sample.setdefault(s.sample_id, []).append((s.sentence_id, s.text, s.valid))
    out = []
    with scenarios.open(encoding="utf-8") as fh:
        for row in csv.DictReader(fh):
            sample = int(row["sample_id"])
            if sample not in by_sample:
                continue
            env = row["environment"].removesuffix(".xml")
            sentences = tuple(sorted(by_sample[sample]))
            out.append(Interaction(sample, env, int(row["objective"]), sentences))
    return sorted(out, key=lambda i: i.sample_id)


# --- the human demonstrations ---------------------------------------------------------------------
@dataclass
class ReplayResult:
    sequence: int
    environment: str
    steps: int
    ok: bool
    failed_step: int | None = None
    failed_instruction: str = ""
    why: str = ""
    goals: list[int] = field(default_factory=list)  # objectives reached (and not at the start)
    nearness: str = REACH_NEARNESS  # the simulator's nearness it was replayed with
    already: int = 0  # instructions refused but changing nothing: done already (a repeat)


def load_sequences(data: Path) -> list[list[str]]:
    path = data / "controller_sequences_unaligned.xml"
    root = ET.parse(path).getroot()
    return [
        [
            (i.text or "").strip()
            for i in point.iter("instruction")
            if (i.text or "").strip() and (i.text or "").strip() != SEPARATOR
        ]
        for point in root.iter("point")
    ]


def replay(data: Path, nearness: str = REACH_NEARNESS) -> list[ReplayResult]:
    """Each non-empty human sequence in every home that has all the objects it names, with the
    robot's nearness (``reach``) or the corpus simulator's (``visited``: ``World``)."""
    from lingua_bt.domains.household.actions import because

    out = []
    homes = {
        p.stem: Household(env=p.stem, data=data, nearness=nearness)
        for p in sorted((data / "environments").glob("*.xml"))
    }
    starts = {env: d.world.snapshot() for env, d in homes.items()}
    reached_before = {env: {n for n in objectives() if reached(d, n)} for env, d in homes.items()}
    for number, steps in enumerate(load_sequences(data)):
        if not steps:
            continue
        names = {w for s in steps for w in s.split()[1:] if w not in ("In", "On", "Near")}
        for env, domain in homes.items():
            if any(domain.world.resolve(n) is None for n in names):
                continue
            domain.world.restore(starts[env])
            before = reached_before[env]
            result = ReplayResult(number, env, len(steps), True, nearness=nearness)
            for index, step in enumerate(steps):
                verb, *args = step.split()
                outcome = domain.world.run(verb, args)
                result.already += int(outcome.already)
                if not outcome.ok:
                    result.ok, result.failed_step, result.failed_instruction = False, index, step
                    result.why = outcome.why or because(domain.world, outcome, domain)
                    break
            result.goals = [n for n in objectives() if n not in before and reached(domain, n)]
            out.append(result)
    return out


# --- the command --------------------------------------------------------------------------------
def run(
    console: Any,
    data: Path | None,
    out: Path,
    limit: int | None,
    seed: int,
    jobs: int = 1,
) -> int:
    data = data or default_data_dir()
    interactions = load_interactions(data)
    if limit is not None:
        interactions = sorted(
            random.Random(seed).sample(interactions, min(limit, len(interactions))),
            key=lambda i: i.sample_id,
        )
    started = time.perf_counter()
    homes: dict[str, list[Interaction]] = {}
    for i in interactions:
        homes.setdefault(i.environment, []).append(i)
    batches = sorted(homes.values(), key=len, reverse=True)  # the longest first: even finish
    modes = (REACH_NEARNESS, VISITED_NEARNESS)
    if jobs > 1:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            played = [pool.submit(run_home, b, str(data)) for b in batches]
            replayed = [pool.submit(replay, data, mode) for mode in modes]
            done = [r for f in played for r in f.result()]
            replays = [r for f in replayed for r in f.result()]
    else:
        done = [r for b in batches for r in run_home(b, str(data))]
        replays = [r for mode in modes for r in replay(data, mode)]
    results = sorted(done, key=lambda r: r.sample_id)
    planners = compare(data)
    wall = time.perf_counter() - started  # everything but starting Python and writing the files
    out.mkdir(parents=True, exist_ok=True)
    report.write(out, results, replays, wall, jobs, planners)
    report.show(console, results, replays, wall, jobs, planners)
    return 0


def as_dicts(items: Iterable[Any]) -> list[dict[str, Any]]:
    return [asdict(i) for i in items]


__all__ = ["InteractionResult", "ReplayResult", "SentenceResult", "classify", "re", "run"]
