"""The parser's configuration: one typed, validated source of costs, limits and word lists."""

from __future__ import annotations

import ast
import shutil
from importlib.resources import files
from pathlib import Path

import pytest

from lingua_bt.errors import ConfigError
from lingua_bt.interfaces.cli import main
from lingua_bt.language.config import LanguageConfig, default_config, load_config
from lingua_bt.language.parser import Parser, parse
from lingua_bt.pipeline import tree_notation
from lingua_bt.trees import conditions

DATA = files("lingua_bt.language.data")
LANGUAGE = Path(__file__).resolve().parents[2] / "src" / "lingua_bt" / "language"


def copy_data(tmp_path: Path) -> Path:
    for name in ("costs.yaml", "closed_class.yaml", "requests.yaml"):
        shutil.copyfile(str(DATA.joinpath(name)), tmp_path / name)
    return tmp_path


def test_the_packaged_configuration_validates() -> None:
    config = load_config()
    assert isinstance(config, LanguageConfig)
    assert config.costs.fragment_penalty > 0 and config.limits.max_results >= 1
    assert "put" in config.words.pp_verbs and config.words.numbers["half"] == 0.5


def test_an_override_changes_one_cost_and_nothing_else() -> None:
    config = load_config(["costs.fragment_penalty=0"])
    assert config.costs.fragment_penalty == 0
    assert config.costs.glue == default_config().costs.glue
    assert config.words == default_config().words


def test_a_cost_is_ablated_without_editing_code() -> None:
    # without the fragment penalty a bare noun phrase outscores the imperative reading
    assert tree_notation(parse("empty dishwasher")) == 'Subtree("empty", "dishwasher")'
    ablated = Parser(config=load_config(["costs.fragment_penalty=0"]))
    result = ablated.parse("empty dishwasher")
    assert result.ok and tree_notation(result) is None
    assert tree_notation(parse("empty dishwasher")) == 'Subtree("empty", "dishwasher")'


def test_a_word_list_can_be_overridden_as_yaml() -> None:
    config = load_config(["words.modals=[can, could]"])
    assert config.words.modals == frozenset({"can", "could"})


@pytest.mark.parametrize(
    ("override", "expected"),
    [
        ("costs.fragmnet_penalty=0", "--set costs.fragmnet_penalty=0: there is no setting"),
        ("costs.glue=lots", "--set costs.glue=lots: costs.glue: Input should be a valid number"),
        ("limits.max_results=0", "limits.max_results: Input should be greater than or equal to 1"),
        ("words.modals=[can, can]", "words.modals: Value error, listed twice: can"),
        ("glue=1", "expected SECTION.NAME=VALUE"),
        ("costs.glue", "expected SECTION.NAME=VALUE"),
    ],
)
def test_bad_overrides_are_named(override: str, expected: str) -> None:
    with pytest.raises(ConfigError) as err:
        load_config([override])
    assert expected in err.value.message


def test_a_bad_file_is_named_with_its_field(tmp_path: Path) -> None:
    data = copy_data(tmp_path)
    costs = data / "costs.yaml"
    costs.write_text(costs.read_text().replace("glue: 1.6", "glue: sticky"))
    with pytest.raises(ConfigError) as err:
        load_config(directory=data)
    assert err.value.message.startswith("costs.yaml: costs.glue: Input should be a valid number")


def test_a_word_listed_twice_in_the_file_is_named(tmp_path: Path) -> None:
    data = copy_data(tmp_path)
    words = data / "closed_class.yaml"
    words.write_text(words.read_text().replace("goal_verbs: [put,", "goal_verbs: [put, put,"))
    with pytest.raises(ConfigError) as err:
        load_config(directory=data)
    assert err.value.message == "closed_class.yaml: goal_verbs: Value error, listed twice: put"


def test_an_unknown_or_missing_cost_in_the_file_is_named(tmp_path: Path) -> None:
    data = copy_data(tmp_path)
    costs = data / "costs.yaml"
    costs.write_text(costs.read_text().replace("  glue: 1.6", "  glew: 1.6"))
    with pytest.raises(ConfigError) as err:
        load_config(directory=data)
    lines = err.value.message.splitlines()
    assert "costs.yaml: costs.glue: Field required" in lines
    assert "costs.yaml: costs.glew: unknown setting" in lines


def test_a_wrong_format_is_named(tmp_path: Path) -> None:
    data = copy_data(tmp_path)
    words = data / "closed_class.yaml"
    words.write_text(words.read_text().replace("format: 1", "format: 2"))
    with pytest.raises(ConfigError, match=r"^closed_class.yaml: format: expected 1$"):
        load_config(directory=data)


def test_sensing_verbs_have_one_source() -> None:
    assert conditions.SENSING_VERBS is default_config().words.sensing_verbs
    for verb in ("see", "hear", "notice", "smell"):
        frame = parse(f"do you {verb} a bell?").frame
        assert frame is not None and frame.to_dict().get("name") == "ask_yes_no", verb


def test_no_word_list_or_cost_is_a_module_constant_of_the_language_stage() -> None:
    """Every word list and cost lives in the configuration: no module of ``language`` binds a
    set or list of words, or a float, at module level (tables of grammar terminals and Penn
    tags are code, and are named as such)."""
    allowed = {
        "_FORM_TERMS",
        "_CLAUSE_BREAK",
        "_NO_GLUE_AFTER",
        "_DIALOGUE",
        "_PRONOUN_LEMMAS",
        "_STRUCTURE",
        "MODIFIER_FORMS",
        "_STATES",
    }
    found = []
    for path in sorted(LANGUAGE.rglob("*.py")):
        if path.name in ("config.py", "tokens.py", "morphology.py", "wordnet.py"):
            continue  # the schema itself; orthography; inflection rules and WordNet's frames
        for node in ast.parse(path.read_text(encoding="utf-8")).body:
            if not isinstance(node, (ast.Assign, ast.AnnAssign)) or node.value is None:
                continue
            names = [
                t.id
                for t in (node.targets if isinstance(node, ast.Assign) else [node.target])
                if isinstance(t, ast.Name)
            ]
            value = node.value
            if isinstance(value, ast.Call) and getattr(value.func, "id", "") == "frozenset":
                value = value.args[0] if value.args else value
            words = isinstance(value, (ast.Set, ast.List, ast.Tuple)) and all(
                isinstance(e, ast.Constant) and isinstance(e.value, str) for e in value.elts
            )
            number = isinstance(value, ast.Constant) and isinstance(value.value, float)
            if (words or number) and not set(names) <= allowed:
                found.append(f"{path.relative_to(LANGUAGE)}: {', '.join(names)}")
    assert not found, found


def test_cli_parse_and_bench_take_set(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["parse", "empty dishwasher"]) == 0
    assert capsys.readouterr().out.strip() == 'Subtree("empty", "dishwasher")'
    assert main(["parse", "--set", "costs.fragment_penalty=0", "empty dishwasher"]) == 0
    assert capsys.readouterr().out.strip() == 'Object("dishwasher")'
    assert main(["parse", "--set", "costs.nope=1", "empty dishwasher"]) == 2
    assert "there is no setting costs.nope" in capsys.readouterr().err
    assert main(["bench", "veil", "--set", "costs.nope=1"]) == 2
    assert "there is no setting costs.nope" in capsys.readouterr().err
    assert main(["bench", "veil", "--golden-update", "--set", "costs.glue=2"]) == 2
    assert "--set does not apply to --golden-update" in capsys.readouterr().err


def test_the_packaged_configuration_is_cached_validated(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    default_config.cache_clear()
    try:
        first = default_config()  # validated, then written
        (cached,) = (tmp_path / "lingua-bt").glob("config-*.pickle")
        assert first == load_config()
        default_config.cache_clear()
        assert default_config() == first  # read back
        cached.write_bytes(b"not a pickle")
        default_config.cache_clear()
        assert default_config() == first  # an unreadable cache is validated afresh and rewritten
        assert cached.read_bytes() != b"not a pickle"
    finally:
        default_config.cache_clear()


def test_a_cache_that_cannot_be_written_changes_nothing(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "lingua-bt").write_text("a file where the cache directory would be")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    default_config.cache_clear()
    try:
        assert default_config() == load_config()
    finally:
        default_config.cache_clear()
