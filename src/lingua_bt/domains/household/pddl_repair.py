"""``domainKnowledge.pddl``, repaired in memory so that a strict PDDL reader can read it.

The file is never edited; these syntactic repairs are made to its text at load time, each one
tested (``tests/domains/household/test_pddl_repair.py``):

1. **Stray parenthesis.** The ``release`` action ends with ``))``, which closes the domain early:
   the domain is re-assembled from its top-level blocks, so unbalanced closers between blocks are
   dropped.
2. **Undeclared constants.** About 56 symbols (``Robot``, ``Microwave``, ``Tv_1``, state names such
   as ``Water``…) are used as constants without a ``(:constants)`` block: one is added, listing
   every non-variable term of every atom.
3. **Overloaded ``pour``.** ``pour`` is declared with one and with two parameters; PDDL wants one
   name per action, so the two-parameter one is renamed ``pour-into`` (``OVERLOADS``).
4. **``keep`` compares a parameter with predicate names** (``(= ?rel In)``): it becomes one
   action per relation, ``keep-in``/``keep-on``/``keep-near``, each with that branch's effect.
5. **Nested ``when``/``forall``.** PDDL allows neither a ``when`` inside a ``when`` nor a
   ``forall`` inside a ``when``: effects are flattened into a conjunction of
   ``(forall (vars) (when (and conditions) literal))``, every condition reading the state before
   the action (the meaning the nesting had).
6. **``moveto`` has no ``:precondition``**: an empty ``(and)`` is given, and the requirements
   gain ``:universal-preconditions`` for the ``forall`` effects.

The semantic defects of the rules (arguments reversed, wrong object names...) are a different
matter, fixed where the rules are compiled (``rules.py``).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from lingua_bt.errors import UsageError

SExpr = str | list["SExpr"]

OVERLOADS = {("pour", 2): "pour-into"}
KEEP_RELATIONS = ("In", "On", "Near")
REQUIREMENTS = (
    ":strips",
    ":equality",
    ":negative-preconditions",
    ":conditional-effects",
    ":universal-preconditions",
)


# --- s-expressions ---------------------------------------------------------------------------
def tokens(text: str) -> Iterator[str]:
    """Parentheses and symbols of PDDL text, comments (``;`` to the end of a line) skipped."""
    for line in text.splitlines():
        line = line.split(";", 1)[0]
        yield from line.replace("(", " ( ").replace(")", " ) ").split()


def read_blocks(text: str) -> list[SExpr]:
    """The top-level lists of the text; closers that match nothing are dropped (repair 1)."""
    stack: list[list[SExpr]] = [[]]
    for tok in tokens(text):
        if tok == "(":
            stack.append([])
        elif tok == ")":
            if len(stack) > 1:
                done = stack.pop()
                stack[-1].append(done)
        else:
            stack[-1].append(tok)
    while len(stack) > 1:  # unclosed at the end: close it
        done = stack.pop()
        stack[-1].append(done)
    return stack[0]


def write(expr: SExpr) -> str:
    if isinstance(expr, str):
        return expr
    return "(" + " ".join(write(e) for e in expr) + ")"


def is_var(term: SExpr) -> bool:
    return isinstance(term, str) and term.startswith("?")


# --- the domain --------------------------------------------------------------------------------
@dataclass(frozen=True)
class RawAction:
    """One ``(:action ...)`` block, as s-expressions."""

    name: str
    parameters: list[str]
    precondition: SExpr
    effect: SExpr


def _sections(domain: list[SExpr]) -> Iterator[list[SExpr]]:
    for block in domain:
        if isinstance(block, list) and block and isinstance(block[0], str):
            yield block


def read_domain(text: str) -> tuple[list[SExpr], list[RawAction]]:
    """The predicates and the actions of the file, each ``(:action`` read on its own."""
    blocks = read_blocks(text)
    define = next((b for b in blocks if isinstance(b, list) and b[:1] == ["define"]), None)
    if define is None:
        raise UsageError("domainKnowledge.pddl has no (define ...) block.")
    # repair 1: the stray ")" after release ended ``define``; the rest of the actions follow it
    body: list[SExpr] = [*define[1:]]
    body.extend(b for b in blocks if b is not define)
    predicates: list[SExpr] = []
    actions: list[RawAction] = []
    for section in _sections(body):
        head = section[0]
        if head == ":predicates":
            predicates = section[1:]
        elif head == ":action":
            actions.append(_action(section))
    return predicates, actions


def _action(section: list[SExpr]) -> RawAction:
    name = str(section[1])
    fields: dict[str, SExpr] = {}
    i = 2
    while i + 1 < len(section):
        key = section[i]
        if isinstance(key, str) and key.startswith(":"):
            fields[key] = section[i + 1]
            i += 2
        else:
            i += 1
    params = fields.get(":parameters", [])
    return RawAction(
        name,
        [p for p in params if isinstance(p, str) and is_var(p)] if isinstance(params, list) else [],
        fields.get(":precondition", ["and"]),  # repair 6: moveto has none
        fields.get(":effect", ["and"]),
    )


# --- repairs 3 and 4: one name per action, no comparison with predicate names -------------------
def split_actions(actions: list[RawAction]) -> list[RawAction]:
    out = []
    for a in actions:
        new_name = OVERLOADS.get((a.name, len(a.parameters)))
        if new_name is not None:
            out.append(RawAction(new_name, a.parameters, a.precondition, a.effect))
        elif a.name == "keep" and len(a.parameters) == 3:
            out.extend(_split_keep(a))
        else:
            out.append(a)
    return out


def _split_keep(a: RawAction) -> list[RawAction]:
    """``keep ?x ?rel ?z`` with ``(when (= ?rel In) ...)`` → ``keep-in ?x ?z`` and so on."""
    x, rel, z = a.parameters
    out = []
    for relation in KEEP_RELATIONS:
        effect = _choose_branch(a.effect, rel, relation)
        out.append(RawAction(f"keep-{relation.lower()}", [x, z], a.precondition, effect))
    return out


def _choose_branch(effect: SExpr, var: str, value: str) -> SExpr:
    if isinstance(effect, str):
        return effect
    if effect[:1] == ["when"] and isinstance(effect[1], list) and effect[1][:1] == ["="]:
        left, right = effect[1][1], effect[1][2]
        if var in (left, right):
            return effect[2] if value in (left, right) else ["and"]
    return [_choose_branch(e, var, value) for e in effect]


# --- repair 5: flat effects ---------------------------------------------------------------------
def flatten_effect(effect: SExpr) -> list[tuple[list[str], list[SExpr], SExpr]]:
    """An effect as ``(forall variables, conditions, literal)`` triples, conditions of the nesting
    gathered (all read the state before the action)."""
    out: list[tuple[list[str], list[SExpr], SExpr]] = []

    def walk(e: SExpr, variables: list[str], conditions: list[SExpr]) -> None:
        if isinstance(e, str) or not e:
            return
        head = e[0]
        if head == "and":
            for part in e[1:]:
                walk(part, variables, conditions)
        elif head == "forall":
            bound = [v for v in e[1] if isinstance(v, str) and is_var(v)] if e[1] else []
            walk(e[2], [*variables, *bound], conditions)
        elif head == "when":
            walk(e[2], variables, [*conditions, e[1]])
        else:
            out.append((variables, conditions, e))

    walk(effect, [], [])
    return out


def _effect_text(effect: SExpr) -> SExpr:
    parts: list[SExpr] = ["and"]
    for variables, conditions, literal in flatten_effect(effect):
        part: SExpr = literal
        if conditions:
            cond: SExpr = conditions[0] if len(conditions) == 1 else ["and", *conditions]
            part = ["when", cond, literal]
        if variables:
            part = ["forall", list(variables), part]
        parts.append(part)
    return parts


# --- repair 2: constants --------------------------------------------------------------------------
def constants(actions: list[RawAction]) -> list[str]:
    """Every non-variable term of an atom or an equality (repair 2)."""
    found: dict[str, None] = {}

    def walk(e: SExpr) -> None:
        if isinstance(e, str) or not e:
            return
        head = e[0]
        if head in ("and", "or", "not", "when", "imply"):
            for part in e[1:]:
                walk(part)
        elif head in ("forall", "exists"):
            walk(e[2])
        else:  # an atom or an equality: its terms
            for term in e[1:]:
                if isinstance(term, str) and not is_var(term):
                    found[term] = None

    for a in actions:
        walk(a.precondition)
        walk(a.effect)
    return list(found)


def repaired_text(text: str, name: str = "simulator") -> tuple[str, list[RawAction]]:
    """The repaired domain as PDDL text, and its actions (as read, after repairs 3-4)."""
    predicates, raw = read_domain(text)
    actions = split_actions(raw)
    lines = [
        f"(define (domain {name})",
        f"(:requirements {' '.join(REQUIREMENTS)})",
        "(:constants " + " ".join(constants(actions)) + ")",
        "(:predicates " + " ".join(write(p) for p in predicates) + ")",
    ]
    for a in actions:
        lines.append(
            f"(:action {a.name} :parameters ({' '.join(a.parameters)})"
            f" :precondition {write(a.precondition)} :effect {write(_effect_text(a.effect))})"
        )
    lines.append(")")
    return "\n".join(lines), actions
