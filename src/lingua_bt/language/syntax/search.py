"""Bounded best-first search over the tag lattice, driving lark's LALR parser.

The grammar (grammar.lark) is LALR(1) over word categories; the tagger gives every word several
categories with costs. A search node is one of lark's interactive parsers (its documented public
API: ``choices``, ``copy``, ``feed_token``) after a prefix of the lattice, with the total cost of
the categories chosen so far. Nodes are expanded cheapest first (ties: deepest first, so the search
behaves like a greedy parse until something fails). A category the current LALR state does not
accept (not in ``choices()``) is rejected by one dictionary lookup, so dead readings cost almost
nothing; an accepted one is fed to a copy of the node's parser. Copies share the values on their
stacks (``copy(deepcopy_values=False)``): lark's tree builder extends the children list of an
inlined repetition node in place (an optimisation for left recursion), so the grammar is built
with a tree class that hands out a copy of its children list instead (``_UnsharedTree``), and no
path ever changes a tree another path holds.

Besides the lattice, the search may insert a GLUE token (a missing conjunction: "fetch a glass fill
it with milk") before a word that can be a verb, at a cost.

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

from lark import Lark, Token, Tree, UnexpectedToken
from lark.parsers.lalr_interactive_parser import InteractiveParser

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


# The skipped readings of a search path, newest first, as a linked list shared between paths.
_Skips = tuple[tuple[int, int], "_Skips"] | None


class _UnsharedTree(Tree[Token]):
    """A lark tree whose ``children`` list is never shared: each read returns a copy.

    lark's LALR tree builder takes an inlined repetition node's ``children`` and extends it in
    place; search paths share the values on their stacks, so it must extend a copy. Only those
    inlined nodes are read while parsing; the Transformer reads each tree's children once.
    """

    @property  # type: ignore[override]
    def children(self) -> list[Any]:
        return list(self._children)

    @children.setter
    def children(self, value: list[Any]) -> None:
        self._children = value


@lru_cache(maxsize=1)
def grammar() -> Lark:
    """The compiled grammar (``grammar.lark``), built once."""
    text = files("lingua_bt.language.syntax").joinpath("grammar.lark").read_text("utf-8")
    return Lark(
        text, parser="lalr", lexer="basic", start="start", cache=True, tree_class=_UnsharedTree
    )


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
    """One complete parse: the lark tree, the summed cost of its categories, and the words it
    skipped (``(position, alternative index)`` of each skipping reading: fillers, "go" in "go
    get", a vocative...), which the tree cannot show."""

    tree: Tree
    cost: float
    skipped: tuple[tuple[int, int], ...] = ()


@dataclass
class SearchOutcome:
    parses: list[Parse]
    furthest: int  # furthest lattice position any reading reached (for error messages)
    expansions: int


class LatticeParser:
    """Runs the best-first search for one compiled grammar."""

    def __init__(self, lark: Lark, costs: Costs, limits: Limits) -> None:
        self._glue_cost = costs.glue
        self._limits = limits
        self._start = lark.parse_interactive()  # no text to lex: copies stay cheap

    def search(self, lattice: list[list[Alt]]) -> SearchOutcome:
        """Best-first search for up to ``limits.max_results`` complete parses of the lattice."""
        limits = self._limits
        n = len(lattice)
        glue_before = glue_positions(lattice)
        heap: list[tuple[float, int, int, int, InteractiveParser, bool, _Skips]] = []
        ticket = itertools.count()  # ties on cost and progress go first-in, first-out

        def push(
            cost: float, pos: int, parser: InteractiveParser, glued: bool, skips: _Skips
        ) -> None:
            heapq.heappush(heap, (cost, -pos, next(ticket), pos, parser, glued, skips))

        push(0.0, 0, self._start, False, None)
        parses: list[Parse] = []
        furthest = 0
        expansions = 0
        advanced_at = 0  # expansion count when ``furthest`` last grew
        stall = limits.stall_expansions + limits.stall_per_word * n
        max_expansions = limits.base_expansions + limits.expansions_per_word * n
        while heap and expansions < max_expansions and len(parses) < limits.max_results:
            if not parses and expansions - advanced_at > stall:
                break
            cost, _, _, pos, parser, glued, skips = heapq.heappop(heap)
            expansions += 1
            if pos > furthest:
                furthest, advanced_at = pos, expansions
            if pos == n:
                tree = _fed(parser, Token("$END", "", 0, 0, 0), end=True)
                if isinstance(tree, Tree):
                    parses.append(Parse(tree, cost, _unlinked(skips)))
                continue
            accepted = parser.choices()
            for k, alt in enumerate(lattice[pos]):
                if alt.term is None:
                    push(cost + alt.cost, pos + alt.length, parser, False, ((pos, k), skips))
                    continue
                if alt.term not in accepted:
                    continue
                tok = Token(alt.term, alt.value, start_pos=pos, line=pos + alt.length, column=k)
                fed = _fed(parser, tok)
                if isinstance(fed, InteractiveParser):
                    push(cost + alt.cost, pos + alt.length, fed, False, skips)
            if pos in glue_before and not glued and "GLUE" in accepted:
                fed = _fed(parser, Token("GLUE", "", start_pos=pos))
                if isinstance(fed, InteractiveParser):
                    push(cost + self._glue_cost, pos, fed, True, skips)
        return SearchOutcome(parses, furthest, expansions)


def _unlinked(skips: _Skips) -> tuple[tuple[int, int], ...]:
    """The skipped readings of a path, in sentence order."""
    out: list[tuple[int, int]] = []
    while skips is not None:
        out.append(skips[0])
        skips = skips[1]
    return tuple(reversed(out))


def _fed(parser: InteractiveParser, token: Token, end: bool = False) -> Any:
    """A copy of ``parser`` that took ``token`` (for ``$END``: the finished tree), else None."""
    copy = parser.copy(deepcopy_values=False)
    try:
        result = copy.feed_token(token)
    except UnexpectedToken:
        return None
    return result if end else copy
