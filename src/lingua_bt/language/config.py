"""The parser's configuration: every hand-set cost, search limit and word list, typed and checked.

One ``LanguageConfig`` is handed to the parser (``Parser(config=...)``); the stages read it from
there, never from a module-level constant. It is loaded from package data, one file per section:

- ``data/costs.yaml``: ``costs`` (the numbers that order readings) and ``limits`` (search bounds);
- ``data/closed_class.yaml``: ``words``, the closed-class vocabulary and every word list;
- ``data/requests.yaml``: ``requests``, the words around a request (politeness, wishes,
  constraints, choices, numbered names).

Each word list has this one source (the trees read ``sensing_verbs`` from it too). ``load_config``
takes overrides ``"section.field=value"`` (the value is YAML: ``0``, ``[see, hear]``), which is how
``lingua parse --set`` and ``lingua bench veil --set`` change or ablate a cost without editing
code. Validation is strict (pydantic): an unknown name, a missing field, a wrong type or a word
listed twice is a ``ConfigError`` naming the file (or the ``--set``) and the field.

The sections are frozen dataclasses, checked by a pydantic ``TypeAdapter`` built when a
configuration is loaded, so importing this module (every ``lingua parse`` does) imports neither
pydantic nor its schemas (their names in the annotations are resolved then). The packaged
configuration, once validated, is kept as a pickle in the user's cache directory, keyed by the
files' text and the sections' fields, so a fresh process reads it without pydantic or YAML (a
missing, stale or unreadable cache is rebuilt; one that cannot be written is skipped).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import pickle
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from importlib.resources import files
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Literal

from lingua_bt import __version__
from lingua_bt.errors import ConfigError

if TYPE_CHECKING:
    from importlib.resources.abc import Traversable

    from pydantic import Field  # resolved in the annotations when a TypeAdapter is built

FORMAT = 1
SOURCES = {
    "costs": "costs.yaml",
    "limits": "costs.yaml",
    "words": "closed_class.yaml",
    "requests": "requests.yaml",
}
# The files that are one section each (the others hold several sections, by name).
WHOLE_FILES = {"closed_class.yaml": "words", "requests.yaml": "requests"}

Cardinality = tuple[Literal["exact", "any", "all", "count"], int | None]
WordSet = frozenset[str]
STRICT = {"extra": "forbid"}  # pydantic's configuration of every section: no unknown names


@dataclass(frozen=True)
class Costs:
    """The numbers that order readings; data/costs.yaml says what each one is for."""

    __pydantic_config__ = STRICT

    # tagging
    unknown_noun: float
    unknown_verb: float
    fallback_noun: float
    multiword_bonus: float
    then_in_place_phrase: float
    genitive_plural: float
    genitive_is: float
    number_noun: float
    closed_word_adjective: float
    closed_word_open_reading: float
    reading_weight_scale: float
    reading_cost_cap: float
    adverb_skipped: float
    noun_first_adverb: float
    compound_noun_bonus: float
    stranded_preposition: float
    serial_verb: float
    vocative: float
    reduced_relative: float
    base_form_participle: float
    manner_adjective: float
    dialogue_word_in_sentence: float
    dialogue_word_alone: float
    conjunction_mismatch: float
    conjunction_final_verb: float
    list_end_task: float
    list_end_noun_bonus: float
    relative_pronoun: float
    that_pronoun: float
    particle_not_phrasal: float
    particle_without_verb: float
    particle_after_bare_verb: float
    preposition_of_phrasal: float
    purpose_to: float
    redundant_to: float
    by_gerund_preposition: float
    verb_preposition_of: float
    condition_and: float
    delay_bonus: float
    await_bonus: float
    for_without_duration: float
    for_duration_preposition: float
    clause_verb_cap: float
    clause_verb_bonus: float
    verb_after_noun: float
    likely_verb_cost: float
    likely_verb_margin: float
    clause_initial_noun: float
    noun_beside_adjective: float
    verb_after_determiner: float
    determiner_adjective: float
    noun_before_noun: float
    min_adjective_weight: float
    rare_verb_weight: float
    lexicalised_senses: int
    # search
    glue: float
    # building frames
    gap: float
    goal_missing: float
    bare_noun_verb: float
    noun_verb_margin: float
    particle_as_destination: float
    split_particles: float
    object_before_recipient: float
    double_object: float
    placed_list_item: float
    # attachment
    of_to_noun: float
    with_content_to_noun: float
    source_to_noun: float
    place_before_goal: float
    value_to_noun: float
    far_noun: float
    creation_verb_pp: float
    with_verb: float
    with_other_verb: float
    complete_object_source: float
    complete_object_other: float
    destination: float
    destination_other: float
    discard_place: float
    takes_pp: float
    verb_pp_otherwise: float
    first_pp_without_object: float
    extra_verb_pp: float
    # choosing among readings
    scorer_weight: float
    fragment_penalty: float
    ellipsis_penalty: float
    dropped_word: float


@dataclass(frozen=True)
class Limits:
    """Bounds on the work per utterance (data/costs.yaml)."""

    __pydantic_config__ = STRICT
    max_results: Annotated[int, Field(ge=1)]
    base_expansions: Annotated[int, Field(ge=1)]
    expansions_per_word: Annotated[int, Field(ge=0)]
    stall_expansions: Annotated[int, Field(ge=1)]
    stall_per_word: Annotated[int, Field(ge=0)]
    max_scorer_calls: Annotated[int, Field(ge=0)]
    max_chain: Annotated[int, Field(ge=0)]
    question_words: Annotated[int, Field(ge=0)]


@dataclass(frozen=True)
class Words:
    """The closed-class vocabulary and the word lists (data/closed_class.yaml says what each is).

    Sections that become tagger entries keep their order (a tuple or a mapping); lists only ever
    tested for membership are sets."""

    __pydantic_config__ = STRICT
    # entries of the tagger: surface form -> what it stands for
    determiners: dict[str, Cardinality]
    pronoun_nouns: dict[str, str]
    pronouns: tuple[str, ...]
    possessives: dict[str, Literal["anaphora", "agent", "speaker"]]
    you: tuple[str, ...]
    speaker: tuple[str, ...]
    prepositions: dict[str, str]
    particles: tuple[str, ...]
    conjunctions: dict[str, Literal["and", "or"]]
    then_words: tuple[str, ...]
    numbers: dict[str, int | float]
    frequencies: dict[str, int]
    control: dict[str, Annotated[str, Field(pattern=r"^[A-Z_]+$")]]  # terminals of grammar.lark
    clause_separators: tuple[str, ...]
    fillers: tuple[str, ...]
    time_units: dict[str, int]
    dialogue: dict[str, Literal["affirmative", "negative", "terminal", "cancel"]]
    cancel_verbs: tuple[str, ...]
    current_activity: tuple[str, ...]
    permissions: tuple[str, ...]
    corrections: dict[str, Literal["replace", "drop", "restart"]]
    forget_last: dict[str, Literal["that", "lesson", "rule"]]
    redo_heads: tuple[str, ...]
    redo_counts: dict[str, int]
    redo_alone: tuple[str, ...]
    duration_bounds: tuple[str, ...]
    # word classes
    amount_words: WordSet
    quantifier_words: WordSet
    length_units: WordSet
    motion_verbs: WordSet
    pp_verbs: WordSet
    apparatus_verbs: WordSet
    goal_verbs: WordSet
    complete_object_verbs: WordSet
    creation_verbs: WordSet
    light_verbs: WordSet
    directional_prepositions: WordSet
    with_verbs: WordSet
    sensing_verbs: WordSet
    goal_ensures: WordSet  # the ENSURE phrases asking for a state to be made so, not tested
    arrival_verbs: dict[str, tuple[str, ...]]
    negative_prefixes: WordSet
    break_words: WordSet
    be_after: WordSet
    also_open: WordSet
    adjective_particles: WordSet
    locative_adverbs: WordSet
    serial_verbs: WordSet
    free_relatives: WordSet
    question_words: WordSet
    copulas: WordSet
    perfect_auxiliaries: WordSet
    do_auxiliaries: WordSet
    modals: WordSet
    partitives: WordSet
    source_prepositions: WordSet
    source_or_goal_prepositions: WordSet
    not_place_prepositions: WordSet
    await_verbs: WordSet
    articles: WordSet
    floating_quantifiers: WordSet
    auxiliaries: WordSet
    negative_quantifiers: dict[str, str]
    recipient_to_verbs: WordSet
    discard_verbs: WordSet
    goal_prepositions: WordSet
    property_adjectives: WordSet
    container_states: WordSet
    filling_verbs: WordSet
    adjective_determiners: WordSet


@dataclass(frozen=True)
class Requests:
    """The words around a request: politeness, wishes, constraints, choices, numbered names
    (data/requests.yaml says what each list is; ``language/requests`` reads them)."""

    __pydantic_config__ = STRICT
    sentence_ends: WordSet
    self_repairs: tuple[str, ...]
    clause_breaks: WordSet
    leads: WordSet
    courtesies: tuple[str, ...]
    openers: tuple[str, ...]
    closers: tuple[str, ...]
    request_prefixes: tuple[str, ...]
    gerund_prefixes: tuple[str, ...]
    wish_prefixes: tuple[str, ...]
    wish_request: str
    state_request: str
    negating_prefixes: tuple[str, ...]
    avoid_gerund: tuple[str, ...]
    negation: str
    emphatic: tuple[str, ...]
    condition_echoes: tuple[str, ...]
    ensure_phrases: tuple[str, ...]
    ensure_paraphrases: tuple[str, ...]
    precautions: tuple[str, ...]
    modal_states: tuple[str, ...]
    modal_moves: tuple[str, ...]
    needs: tuple[str, ...]
    contrasts: tuple[str, ...]
    choice_openers: tuple[str, ...]
    hedges_after_or: tuple[str, ...]
    number_words: tuple[str, ...]
    ordinals: dict[str, int]
    state_verbs: tuple[str, ...]
    intensifiers: tuple[str, ...]
    copulas: WordSet
    ambient_subjects: WordSet
    location_verbs: tuple[str, ...]
    story_subjects: WordSet
    wish_markers: tuple[str, ...]
    closer_followers: WordSet
    order_prepositions: WordSet
    gap_prepositions: WordSet


@dataclass(frozen=True)
class LanguageConfig:
    """Everything the parser is configured with besides the lexicon."""

    __pydantic_config__ = STRICT
    costs: Costs
    limits: Limits
    words: Words
    requests: Requests


def load_config(
    overrides: Sequence[str] = (), directory: Traversable | None = None
) -> LanguageConfig:
    """The configuration in ``directory`` (default: the packaged data) with ``overrides``
    ("costs.glue=2", "words.modals=[can]")."""
    directory = directory or files("lingua_bt.language.data")
    raw: dict[str, Any] = {}
    for name in dict.fromkeys(SOURCES.values()):
        data = _read(directory, name)
        if name in WHOLE_FILES:
            raw[WHOLE_FILES[name]] = data
        else:
            raw.update(data)
    overridden: dict[tuple[str, ...], str] = {}
    for item in overrides:
        path, value = _override(item)
        _assign(raw, path, value, item)
        overridden[path] = item
    return _validate(raw, overridden)


@lru_cache(maxsize=1)
def default_config() -> LanguageConfig:
    """The packaged configuration, loaded once (it is immutable): from the cache when it holds
    this configuration, else validated (and cached)."""
    directory = files("lingua_bt.language.data")
    texts = [_text(directory, name) for name in dict.fromkeys(SOURCES.values())]
    path = _cache_dir() / f"config-{_fingerprint(texts)}.pickle"
    try:
        cached = pickle.loads(path.read_bytes())
        if isinstance(cached, LanguageConfig):
            return cached
    except Exception:  # missing, unreadable or from another version: validate instead
        pass
    config = load_config()
    _save(path, pickle.dumps(config, protocol=pickle.HIGHEST_PROTOCOL))
    return config


def _validate(raw: dict[str, Any], overridden: dict[tuple[str, ...], str]) -> LanguageConfig:
    """The sections checked and converted by pydantic (imported only now), or a ConfigError
    naming every problem."""
    from pydantic import Field, TypeAdapter, ValidationError  # noqa: F401 (Field: annotations)

    problems: list[Any] = [
        p for section in WHOLE_FILES.values() for p in _listed_twice(raw.get(section), section)
    ]
    try:
        config = TypeAdapter(LanguageConfig).validate_python(raw)
    except ValidationError as err:
        problems += err.errors()
    if problems:
        raise ConfigError(_explain(problems, overridden))
    return config


def _listed_twice(words: Any, section: str) -> list[dict[str, Any]]:
    """A word given twice in one list of a word section (a slip the sets would hide)."""
    problems: list[dict[str, Any]] = []
    for name, value in (words or {}).items() if isinstance(words, dict) else ():
        if isinstance(value, list):
            twice = [str(w) for w in dict.fromkeys(value) if value.count(w) > 1]
            if twice:
                message = f"Value error, listed twice: {', '.join(twice)}"
                problems.append({"loc": (section, name), "type": "value_error", "msg": message})
    return problems


def _fingerprint(texts: list[str]) -> str:
    """What the cached configuration depends on: the files, the sections' fields, the versions."""
    fields = {
        cls.__name__: [(f.name, str(f.type)) for f in dataclasses.fields(cls)]
        for cls in (LanguageConfig, Costs, Limits, Words, Requests)
    }
    key = json.dumps([FORMAT, __version__, sys.version, texts, fields])
    return hashlib.sha256(key.encode("utf-8")).hexdigest()[:24]


def _cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "lingua-bt"


def _save(path: Path, data: bytes) -> None:
    """Write the cache file whole (a temporary file renamed over it), or not at all."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, temporary = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".tmp")
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(temporary, path)
    except OSError:  # a read-only home: every process validates, nothing else changes
        pass


def _text(directory: Traversable, name: str) -> str:
    try:
        return directory.joinpath(name).read_text("utf-8")
    except OSError as err:
        raise ConfigError(f"{name}: cannot be read: {err.strerror or err}") from None


def _read(directory: Traversable, name: str) -> dict[str, Any]:
    """One YAML file, without its ``format`` line (which must be the current one)."""
    import yaml  # only when a file is read: a cached configuration needs no YAML

    text = _text(directory, name)
    try:
        data = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except yaml.YAMLError as err:
        raise ConfigError(f"{name}: not valid YAML: {err}") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ConfigError(f"{name}: format: expected {FORMAT}")
    return {k: v for k, v in data.items() if k != "format"}


def _override(item: str) -> tuple[tuple[str, ...], Any]:
    """Split "costs.glue=2" into its path and its (YAML) value."""
    import yaml

    name, sep, text = item.partition("=")
    path = tuple(name.strip().split("."))
    if not sep or len(path) < 2 or not all(path) or path[0] not in SOURCES:
        raise ConfigError(
            f"--set {item}: expected SECTION.NAME=VALUE with SECTION one of "
            f"{', '.join(SOURCES)} (e.g. costs.fragment_penalty=0)"
        )
    try:
        return path, yaml.safe_load(text)
    except yaml.YAMLError:
        raise ConfigError(f"--set {item}: the value is not valid YAML") from None


def _assign(raw: dict[str, Any], path: tuple[str, ...], value: Any, item: str) -> None:
    node = raw
    for key in path[:-1]:
        node = node.get(key) if isinstance(node, dict) else None  # type: ignore[assignment]
        if not isinstance(node, dict):
            raise ConfigError(f"--set {item}: there is no setting {'.'.join(path)}")
    if path[-1] not in node and len(path) == 2:
        raise ConfigError(f"--set {item}: there is no setting {'.'.join(path)}")
    node[path[-1]] = value


UNKNOWN = {"extra_forbidden", "unexpected_keyword_argument"}  # pydantic's words for it
MISSING = {"missing", "missing_argument"}


def _explain(problems: Sequence[Any], overridden: dict[tuple[str, ...], str]) -> str:
    """One line per problem (pydantic's error dicts), naming where the value came from and the
    field."""
    lines = []
    for problem in problems:
        loc = tuple(str(part) for part in problem["loc"])
        item = next((i for path, i in overridden.items() if loc[: len(path)] == path), None)
        if item is not None:
            source, field = f"--set {item}", ".".join(loc)
        else:  # closed_class.yaml is the ``words`` section itself, requests.yaml ``requests``
            source = SOURCES.get(loc[0], "configuration")
            field = ".".join(loc[1:] if loc[0] in WHOLE_FILES.values() else loc)
        message = problem["msg"]
        if problem["type"] in UNKNOWN:
            message = "unknown setting"
        elif problem["type"] in MISSING:
            message = "Field required"
        lines.append(f"{source}: {field}: {message}")
    return "\n".join(lines)
