"""The method file format, checked at load: a bounded YAML reader and a pydantic schema.

A method file is read in three steps, each refusing what it cannot vouch for with an error that
names the file and the field (``methods[0].steps[1]``):

1. **Bounded YAML.** Before anything is built, the document's events are walked for two limits:
   nesting depth (a 5,000-deep list would exhaust the stack later) and the size of the document
   with every alias expanded (an 800-byte "billion laughs" file expands to millions of nodes that
   every later step would walk). Then PyYAML's safe loader (libyaml's when present) reads it.
2. **Structure** (pydantic, strict): ``format``, ``label`` and ``methods``, each method's fields
   and their types; unknown fields are refused by name, so a typo never passes silently.
3. **Meaning**: every ``?x`` in a condition or step names a parameter of its method, conditions
   have one or two terms, steps are ``label(arg, ...)``, a body decodes to frames whose
   parameters are declared, and each method's label is the file's.
"""

from __future__ import annotations

import re
from typing import Annotated, Any

import yaml
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    StringConstraints,
    ValidationError,
)

from lingua_bt.frames import Frame, Param, Task, frame_from_dict, walk
from lingua_bt.memory.method import FORMAT

MAX_DEPTH = 100  # nesting levels of YAML (a learned body is rarely deeper than 20)
MAX_NODES = 100_000  # YAML nodes with aliases expanded
LABEL_PATTERN = r"[A-Za-z][A-Za-z0-9_-]{0,79}"
NAME_PATTERN = r"[A-Za-z_][A-Za-z0-9_]{0,39}"
TYPE_PATTERN = r"[A-Za-z_][A-Za-z0-9_ '-]{0,59}"  # object types may be phrases: "instant ramen"
_LABEL = re.compile(LABEL_PATTERN)
_STEP = re.compile(rf"\s*({LABEL_PATTERN})\s*\(([^()]*)\)\s*")
_TERM = re.compile(r"\??[A-Za-z0-9_][A-Za-z0-9_ -]{0,79}")


class LimitExceeded(Exception):
    """A YAML document over one of the reader's limits."""


def valid_label(label: str) -> bool:
    """Is ``label`` safe as a method name and as a file name (no path, no dot, no space)?"""
    return isinstance(label, str) and _LABEL.fullmatch(label) is not None


# --- 1. bounded YAML ------------------------------------------------------------------------
# libyaml (PyYAML's C extension) when it is there: method files are re-read on every save.
_LOADER: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_DUMPER: Any = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
_OPEN = (yaml.SequenceStartEvent, yaml.MappingStartEvent)
_CLOSE = (yaml.SequenceEndEvent, yaml.MappingEndEvent)


def check_limits(text: str) -> None:
    """Walk the document's events (no objects are built) and refuse it if it nests deeper than
    ``MAX_DEPTH`` or would expand, counting each alias as the whole node it stands for, to more
    than ``MAX_NODES`` values. The parser works without recursion, so any depth is safe here."""
    anchored: dict[str, int] = {}
    stack: list[list[Any]] = [[None, 0]]  # [anchor, size so far] of each open collection

    def add(size: int) -> None:
        stack[-1][1] += size
        if stack[-1][1] > MAX_NODES:
            raise LimitExceeded(
                f"it expands to more than {MAX_NODES:,} values (aliases used as a bomb?)"
            )

    for event in yaml.parse(text, Loader=_LOADER):
        if isinstance(event, _OPEN):
            if len(stack) > MAX_DEPTH:
                raise LimitExceeded(f"it is nested more than {MAX_DEPTH} levels deep")
            stack.append([event.anchor, 1])
        elif isinstance(event, _CLOSE):
            anchor, size = stack.pop()
            if anchor is not None:
                anchored[anchor] = size
            add(size)
        elif isinstance(event, yaml.ScalarEvent):
            if event.anchor is not None:
                anchored[event.anchor] = 1
            add(1)
        elif isinstance(event, yaml.AliasEvent):
            add(anchored.get(event.anchor or "", 1))


def load_yaml(text: str) -> Any:
    """The document, after ``check_limits``."""
    check_limits(text)
    return yaml.load(text, Loader=_LOADER)


class Dumper(_DUMPER):  # type: ignore[misc, valid-type]
    """Plain YAML: a value used twice is written twice, never as an anchor and alias."""

    def ignore_aliases(self, data: Any) -> bool:
        return True


# --- 2. structure ---------------------------------------------------------------------------
def _condition(value: list[str] | dict[str, list[str]]) -> list[str] | dict[str, list[str]]:
    atom = value["not"] if isinstance(value, dict) else value
    if isinstance(value, dict) and set(value) != {"not"}:
        raise ValueError("a negated condition is {not: [predicate, term, ...]}")
    if not 2 <= len(atom) <= 3:
        raise ValueError(
            f"a condition is [predicate, term] or [predicate, term, term], e.g. [in, ?x, bin] "
            f"(got {atom})"
        )
    for term in atom:
        if not _TERM.fullmatch(term):
            raise ValueError(f"{term!r} is not a predicate, ?parameter or object name")
    return value


Label = Annotated[str, StringConstraints(pattern=f"^{LABEL_PATTERN}$")]
Name = Annotated[str, StringConstraints(pattern=f"^{NAME_PATTERN}$")]
TypeName = Annotated[str, StringConstraints(pattern=f"^{TYPE_PATTERN}$")]
Condition = Annotated[list[str] | dict[str, list[str]], AfterValidator(_condition)]
Text = Annotated[str | None, Field(max_length=2000)]


class ParamModel(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)
    name: Name
    type: TypeName = "thing"


class ConditionalEffectModel(BaseModel):
    """ "when red(?x): in(?x, bin)": effects that happen when the conditions hold."""

    model_config = ConfigDict(extra="forbid", strict=True)
    when: list[Condition] = Field(default_factory=list, max_length=20)
    effects: list[Condition] = Field(min_length=1, max_length=20)
    forall: list[ParamModel] = Field(default_factory=list, max_length=5)


class MethodModel(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)
    label: Label
    params: list[ParamModel] = Field(default_factory=list, max_length=10)
    preconditions: list[Condition] = Field(default_factory=list)
    effects: list[Condition] = Field(default_factory=list)
    doc: Text = ""
    learned: bool = False
    words: Text = ""
    primitive: Label | None = None
    body: dict[str, Any] | None = None
    steps: list[Annotated[str, StringConstraints(max_length=400)]] | None = None
    step_parameters: list[list[Name]] | None = None  # derived; written for people to read
    conditional_effects: list[ConditionalEffectModel] = Field(default_factory=list, max_length=20)


class MethodFile(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)
    format: Annotated[int, Field(ge=1, le=FORMAT)] = FORMAT
    label: Label | None = None
    methods: list[MethodModel] = Field(min_length=1, max_length=100)


def structure(doc: Any) -> MethodFile:
    """The document as a ``MethodFile``, or ``FileProblem`` naming the first bad field."""
    if not isinstance(doc, dict):
        raise FileProblem("", "is not a mapping with format, label and methods")
    if isinstance(doc.get("format"), int) and doc["format"] > FORMAT:
        raise FileProblem(
            "format", f"is {doc['format']}; I only know formats up to {FORMAT} (a newer lingua?)"
        )
    try:
        return MethodFile.model_validate(doc)
    except ValidationError as err:
        first = err.errors()[0]
        more = err.error_count() - 1
        where = _path(first["loc"])
        got = _got(first["input"])
        tail = f"; and {more} more problem(s)" if more else ""
        message = first["msg"].removeprefix("Value error, ")
        raise FileProblem(where, f"{message}{got}{tail}") from None


def _got(value: Any) -> str:
    """What was found instead, briefly (with a hint for YAML's most common surprise)."""
    if isinstance(value, dict):
        if len(value) == 1 and next(iter(value.values())) is None:
            key = next(iter(value))
            return f' (YAML read ?{key} as a mapping key: write "?{key}" in quotes)'
        return " (got a mapping)"
    if isinstance(value, list):
        return " (got a list)"
    return f" (got {value!r})"


def _path(loc: tuple[Any, ...]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif part in ("list[str]", "dict[str,list[str]]"):
            continue  # pydantic's name of the union branch, not a field
        else:
            out += f".{part}" if out else str(part)
    return out


class FileProblem(Exception):
    """What is wrong with a method file, and where (a field path like ``methods[0].steps[1]``)."""

    def __init__(self, where: str, what: str) -> None:
        super().__init__(f"{where} {what}".strip())
        self.where, self.what = where, what


# --- 3. meaning -----------------------------------------------------------------------------
def check_meaning(parsed: MethodFile, stem: str) -> list[dict[str, Any]]:
    """The methods as plain dicts ready for ``Method.from_dict``, after the checks that need
    more than one field (bound parameters, labels); raises ``FileProblem``."""
    label = parsed.label or stem
    if label != stem:
        raise FileProblem("label", f"is {label!r} but the file is {stem}.yaml")
    out = []
    for i, method in enumerate(parsed.methods):
        where = f"methods[{i}]"
        if method.label != label:
            raise FileProblem(f"{where}.label", f"is {method.label!r}, not the file's {label!r}")
        names = [p.name for p in method.params]
        if len(set(names)) != len(names):
            raise FileProblem(f"{where}.params", f"name a parameter twice ({', '.join(names)})")
        ways = [k for k in ("primitive", "body", "steps") if getattr(method, k) is not None]
        if len(ways) != 1:
            raise FileProblem(where, "needs exactly one of primitive, body and steps")
        for field in ("preconditions", "effects"):
            for j, condition in enumerate(getattr(method, field)):
                atom = condition["not"] if isinstance(condition, dict) else condition
                _bound(atom[1:], names, f"{where}.{field}[{j}]")
        for j, clause in enumerate(method.conditional_effects):
            scope = names + [p.name for p in clause.forall]  # its own variables are bound too
            for part in ("when", "effects"):
                for k, condition in enumerate(getattr(clause, part)):
                    atom = condition["not"] if isinstance(condition, dict) else condition
                    _bound(atom[1:], scope, f"{where}.conditional_effects[{j}].{part}[{k}]")
        for j, step in enumerate(method.steps or []):
            match = _STEP.fullmatch(step)
            if match is None:
                raise FileProblem(
                    f"{where}.steps[{j}]", f"{step!r} is not label(arg, ...), e.g. move_to(?x)"
                )
            args = [a.strip() for a in match.group(2).split(",") if a.strip()]
            _bound(args, names, f"{where}.steps[{j}]")
        if method.body is not None:
            _check_body(method.body, names, f"{where}.body")
        data = method.model_dump(exclude_none=True, exclude={"step_parameters"})
        data["doc"], data["words"] = method.doc or "", method.words or ""
        out.append(data)
    return out


def _bound(terms: list[str], names: list[str], where: str) -> None:
    for term in terms:
        if term.startswith("?") and term[1:] not in names:
            known = ", ".join("?" + n for n in names) or "none"
            raise FileProblem(where, f"uses {term}, which is not a parameter (parameters: {known})")


def _check_body(body: dict[str, Any], names: list[str], where: str) -> None:
    try:
        frame = frame_from_dict(body)
        frames = list(walk(frame)) if isinstance(frame, Frame) else []
    except (KeyError, TypeError, ValueError, AttributeError, IndexError) as err:
        raise FileProblem(where, f"is not a valid frame ({type(err).__name__}: {err})") from None
    if not frames:
        raise FileProblem(where, "is not a frame")
    for sub in frames:
        if isinstance(sub, Param) and sub.name not in names:
            known = ", ".join(names) or "none"
            raise FileProblem(where, f"uses parameter {sub.name!r}, not declared ({known})")
        if isinstance(sub, Task) and not valid_label(sub.name):
            raise FileProblem(where, f"calls {sub.name!r}, which is not a method label")
