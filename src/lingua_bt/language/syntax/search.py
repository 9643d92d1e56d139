"""Bounded best-first search over the tag lattice, driving lark's LALR parse table.

The grammar (grammar.lark) is LALR(1) over word categories; the tagger gives every word several
categories with costs. A search node is an LALR stack (states and values) after a prefix of the
lattice, with the total cost of the categories chosen so far. Nodes are expanded cheapest first
(ties:
deepest first, so the search behaves like a greedy parse until something fails). A category the LALR
table does not accept in the node's state is rejected by one dictionary lookup, so dead readings
cost
almost nothing; an accepted one copies the two stacks (values are lark trees, shared, never
mutated).

Besides the lattice, the search may insert a GLUE token (a missing conjunction: "get the water pour
it
into the bowl") before a word that can be a verb, at a cost.

The work is bounded three times (``config.Limits``): at most ``max_results`` complete parses, at
most ``base_expansions`` plus ``expansions_per_word`` per word node expansions, and, before the
first parse, at most a stall budget (``stall_expansions`` plus ``stall_per_word`` per word) of
expansions without any reading getting further into the sentence: the search is stuck before a
word it cannot fit, and a failing sentence would otherwise spend the whole budget re-ordering
readings of the words before it (a long utterance has more readings of its earlier clauses to
try before the best one gets past a hard spot, so the budget grows with the length). The caller
scores the complete parses it gets.
"""

from __future__ import annotations

import heapq
import itertools
from dataclasses import dataclass
from functools import lru_cache
from importlib.resources import files
from typing import Any

from lark import Lark, Token, Tree
from lark.parsers.lalr_analysis import Shift

from lingua_bt.language.config import Costs, Limits
from lingua_bt.language.syntax.tagging import Alt

# Terminals before which no missing conjunction is assumed (they join or govern what follows).
_NO_GLUE_AFTER = frozenset(
    {
        "AND",
        "COMMA",
        "THEN",
        "OR",
        "ELSE",
        "TOV",
        "IF",
        "WHEN",
        "WHENEVER",
        "UNTIL",
        "WHILE",
        "UNLESS",
        "NOT",
        "NEVER",
        "DO",
        "KEEP",
        "BEGIN",
        "FOREVER",
        "STOP",
    }
)


@lru_cache(maxsize=1)
def grammar() -> Lark:
    """The compiled grammar (``grammar.lark``), built once."""
    text = files("lingua_bt.language.syntax").joinpath("grammar.lark").read_text("utf-8")
    return Lark(text, parser="lalr", lexer="basic", start="start", cache=True)


def glue_positions(lattice: list[list[Alt]]) -> set[int]:
    """Where a missing conjunction may be assumed: before a word that can be a verb."""
    out: set[int] = set()
    for i in range(1, len(lattice)):
        if any(a.term == "VERB" for a in lattice[i]) and not any(
            a.term in _NO_GLUE_AFTER for a in lattice[i - 1]
        ):
            out.add(i)
    return out


@dataclass(frozen=True)
class Parse:
    """One complete parse: the lark tree and the summed cost of its categories."""

    tree: Tree
    cost: float


@dataclass
class SearchOutcome:
    parses: list[Parse]
    furthest: int  # furthest lattice position any reading reached (for error messages)
    expansions: int


def _non_mutating(callback: Any) -> Any:
    """Wrap a lark tree-builder callback so it never mutates a child tree.

    lark's LALR tree builder extends the children list of an inlined repetition node in place (an
    optimisation for left recursion). Search nodes share value stacks, so such a node may belong to
    several paths; copying the list of inlined children first keeps every path's trees intact.
    """

    def call(children: list[Any]) -> Any:
        safe = [
            Tree(c.data, list(c.children)) if isinstance(c, Tree) and c.data.startswith("_") else c
            for c in children
        ]
        return callback(safe)

    return call


class LatticeParser:
    """Runs the best-first search for one compiled grammar."""

    def __init__(self, lark: Lark, costs: Costs, limits: Limits) -> None:
        self._glue_cost = costs.glue
        self._limits = limits
        conf = lark.parse_interactive("").parser_state.parse_conf
        self._states: dict[Any, dict[str, tuple[Any, Any]]] = conf.states
        self._callbacks = {rule: _non_mutating(cb) for rule, cb in conf.callbacks.items()}
        self._start = conf.start_state
        self._end = conf.end_state

    def _feed(self, states: list[Any], values: list[Any], token: Token, is_end: bool) -> Any:
        """Feed one token to (copies of) the stacks; return (states, values, result) or None."""
        table = self._states
        callbacks = self._callbacks
        while True:
            action = table[states[-1]].get(token.type)
            if action is None:
                return None
            kind, arg = action
            if kind is Shift:
                states.append(arg)
                values.append(token)
                return states, values, None
            size = len(arg.expansion)
            if size:
                children = values[-size:]
                del states[-size:]
                del values[-size:]
            else:
                children = []
            value = callbacks[arg](children)
            goto = table[states[-1]][arg.origin.name]
            states.append(goto[1])
            values.append(value)
            if is_end and states[-1] == self._end:
                return states, values, value

    def search(self, lattice: list[list[Alt]]) -> SearchOutcome:
        """Best-first search for up to ``limits.max_results`` complete parses of the lattice."""
        limits = self._limits
        n = len(lattice)
        glue_before = glue_positions(lattice)
        heap: list[tuple[float, int, int, int, list[Any], list[Any], bool]] = []
        ticket = itertools.count()  # ties on cost and progress go first-in, first-out

        def push(cost: float, pos: int, states: list[Any], values: list[Any], glued: bool) -> None:
            heapq.heappush(heap, (cost, -pos, next(ticket), pos, states, values, glued))

        push(0.0, 0, [self._start], [], False)
        parses: list[Parse] = []
        furthest = 0
        expansions = 0
        advanced_at = 0  # expansion count when ``furthest`` last grew
        table = self._states
        stall = limits.stall_expansions + limits.stall_per_word * n
        max_expansions = limits.base_expansions + limits.expansions_per_word * n
        while heap and expansions < max_expansions and len(parses) < limits.max_results:
            if not parses and expansions - advanced_at > stall:
                break
            cost, _, _, pos, states, values, glued = heapq.heappop(heap)
            expansions += 1
            if pos > furthest:
                furthest, advanced_at = pos, expansions
            if pos == n:
                end = self._feed(list(states), list(values), Token("$END", "", 0, 0, 0), True)
                if end is not None and end[2] is not None:
                    parses.append(Parse(end[2], cost))
                continue
            accepted = table[states[-1]]
            for k, alt in enumerate(lattice[pos]):
                if alt.term is None:
                    push(cost + alt.cost, pos + alt.length, states, values, False)
                    continue
                if alt.term not in accepted:
                    continue
                tok = Token(alt.term, alt.value, start_pos=pos, line=pos + alt.length, column=k)
                fed = self._feed(list(states), list(values), tok, False)
                if fed is None:
                    continue
                push(cost + alt.cost, pos + alt.length, fed[0], fed[1], False)
            if pos in glue_before and not glued and "GLUE" in accepted:
                fed = self._feed(
                    list(states), list(values), Token("GLUE", "", start_pos=pos), False
                )
                if fed is not None:
                    push(cost + self._glue_cost, pos, fed[0], fed[1], True)
        return SearchOutcome(parses, furthest, expansions)
