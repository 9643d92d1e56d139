"""PDDL out: what the robot knows as a PDDL domain, and its world with a goal as a problem.

``lingua export --format pddl`` writes, through the planner's own writer (``planning.pddl``, the
one ``lingua bench planner`` uses for Fast Downward and pyperplan):

* the domain: every method with effects, primitive or taught (shipped, learned, imported), as a
  typed action with its preconditions (negative ones natively, or compiled away for STRIPS-only
  planners) and its effects (``when`` and ``forall`` clauses where a method's effects are
  conditional; for STRIPS-only planners one action per way the conditions turn out, a clause
  over ``forall`` variables left out and said so at the top). Methods
  without effects are left out, as lingua's planner leaves them out: nothing can be planned with
  them. A comment at the top says what went in and what was left out;
* the problem: the world as it is (the domain's start, or after a script), with a goal given as
  atoms in the notation of method conditions, ``in(block_1, bin); not open(gripper)``, over the
  world's object ids (``docs/interop.md``).

The goal is checked against the world before anything is written: atoms that do not parse, terms
that are parameters (``?x``) or name nothing in the world, predicates no method and no relation of
the world knows, each with a clear message.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from lingua_bt.errors import UsageError
from lingua_bt.interop.names import NotationError, parse_atoms
from lingua_bt.memory.method import Condition, Method
from lingua_bt.planning.pddl import ActionSchema, PddlWriter
from lingua_bt.world.kb import KnowledgeBase

DOMAIN_FILE, PROBLEM_FILE = "domain.pddl", "problem.pddl"


@dataclass(frozen=True)
class PddlFiles:
    domain: str
    problem: str | None  # None: no goal was given

    def text(self) -> str:
        """Both, one after the other (for a terminal)."""
        return self.domain + ("\n" + self.problem if self.problem is not None else "")


def parse_goal(
    texts: Iterable[str], kb: KnowledgeBase, methods: Sequence[Method]
) -> list[Condition]:
    """The goal atoms of ``--goal`` texts (each ``atom; not atom; ...``), checked in the world."""
    goal: list[Condition] = []
    for text in texts:
        try:
            goal.extend(parse_atoms(text))
        except NotationError:
            raise UsageError(
                f"--goal {text!r} is not a list of atoms: write them like "
                '"in(block_1, bin); not open(gripper)", over the ids of things in the world.'
            ) from None
    mentioned = {c.predicate for m in methods for c in ActionSchema.of(m).conditions()}
    known = mentioned | set(kb.predicates())
    for atom in goal:
        if atom.predicate not in known:
            raise UsageError(
                f"--goal: no method and nothing in the world knows {atom.predicate!r} "
                f"(known: {', '.join(sorted(known))})."
            )
        for term in atom.terms:
            if term.startswith("?"):
                raise UsageError(f"--goal: {atom} names a parameter; a goal names things.")
            if term not in kb:
                things = ", ".join(t.id for t in kb.things()[:20])
                raise UsageError(f"--goal: there is no {term!r} in the world (things: {things}).")
    return goal


def export_pddl(
    methods: Sequence[Method],
    kb: KnowledgeBase,
    goal: Sequence[Condition],
    name: str,
    strips: bool = False,
) -> PddlFiles:
    """The domain of ``methods`` in ``kb``'s types, and, when there is a goal, the problem of
    making it true in ``kb``'s world. ``strips``: negations and conditional effects compiled
    away (pyperplan)."""
    planned = [m for m in methods if plans_with(m)]
    negation, effects = ("complement", "split") if strips else ("native", "when")
    try:
        writer = PddlWriter(planned, kb, name=name, negation=negation, effects=effects)
    except ValueError as err:
        raise UsageError(f"--strips: {err}; export without --strips (with 'when').") from None
    domain = _header(methods, planned, writer.dropped if strips else None) + writer.domain(goal)
    problem = writer.problem(goal, name=f"{name}-goal") if goal else None
    return PddlFiles(domain, problem)


def plans_with(method: Method) -> bool:
    """Can a planner use the method: has its action an effect (unconditional or in a clause)?"""
    return any(clause.effects for clause in ActionSchema.of(method).clauses)


def _header(
    methods: Sequence[Method], planned: Sequence[Method], dropped: Sequence[str] | None
) -> str:
    """What went in; ``dropped``: written for STRIPS, the actions that lost ``forall`` effects."""
    primitive = sum(1 for m in planned if m.primitive is not None)
    chosen = {id(m) for m in planned}
    left_out = sorted({m.label for m in methods if id(m) not in chosen})
    lines = [
        "; written by lingua export --format pddl"
        + (
            " --strips (negations compiled away, an action per way its conditions turn out)"
            if dropped is not None
            else ""
        ),
        f"; {len(planned)} methods: {primitive} of the robot's own, "
        f"{len(planned) - primitive} taught",
    ]
    if dropped:
        lines.append(
            "; effects for every thing of a type (forall) left out, STRIPS having none: "
            + ", ".join(dropped)
        )
    if left_out:
        listed = ", ".join(left_out[:12]) + (
            f" and {len(left_out) - 12} more" if len(left_out) > 12 else ""
        )
        lines.append(f"; left out, having no effects to plan with: {listed}")
    return "\n".join(lines) + "\n"


def write_pddl(files: PddlFiles, output: Path) -> list[Path]:
    """``output`` ending in ``.pddl`` is the domain file, the problem going beside it as
    ``<stem>-problem.pddl``; anything else is a directory (made if need be) that gets
    ``domain.pddl`` and ``problem.pddl``. Returns the files written."""
    if output.suffix == ".pddl":
        targets = [output, output.with_name(f"{output.stem}-problem.pddl")]
    else:
        try:
            output.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise UsageError(f"can't make the folder {output}: {err.strerror}") from None
        targets = [output / DOMAIN_FILE, output / PROBLEM_FILE]
    written = []
    for path, text in zip(targets, (files.domain, files.problem), strict=True):
        if text is None:
            continue
        try:
            path.write_text(text, encoding="utf-8")
        except OSError as err:
            raise UsageError(f"can't write {path}: {err.strerror}") from None
        written.append(path)
    return written
