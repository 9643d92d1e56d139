"""The real BehaviorTree.CPP engine (behaviortreepy): exported files load in its factory, and the
shipped scenarios, ticked by it with leaves bound to the simulated domains, end in the same world
as the py_trees run."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from shipped import turns, undeclared

from lingua_bt.dialogue.script import read_script
from lingua_bt.domains import make_domain
from lingua_bt.domains.household.loader import default_data_dir
from lingua_bt.interop.engine import Engine
from lingua_bt.interop.export import export_methods
from lingua_bt.interop.replay import RecordingSession, record, replay
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.memory.store import MethodStore

REPO = Path(__file__).resolve().parents[2]
EXAMPLE_METHODS = REPO / "src" / "lingua_bt" / "examples" / "tabletop" / "methods"


def engine_for(domain_name: str, directory: Path | None) -> Engine:
    domain = make_domain(domain_name)
    methods = MethodRegistry(domain.primitives())
    for method in MethodStore(directory).load().methods if directory else []:
        methods.add(method)
    return Engine(domain, methods)


def every_tree_instantiates(engine: Engine, text: str) -> list[str]:
    """Register a file, then build each of its trees (BT.CPP checks nodes, ports, remaps);
    its TreeNodesModel declares every node, call and port it uses (so Groot2 opens it)."""
    assert undeclared(text) == []
    engine.load(text)
    ids = [t.get("ID", "") for t in ET.fromstring(text).iter("BehaviorTree")]
    for tree_id in ids:
        engine.job(tree_id)
    return ids


@pytest.mark.parametrize(
    ("domain_name", "fixture"),
    [
        ("tabletop", "sorting_methods"),
        ("tabletop", None),
        ("patrol", "patrol_methods"),
        ("patrol", "go_to_methods"),
        ("bell", None),
    ],
)
def test_every_library_loads_in_the_factory(
    domain_name: str, fixture: str | None, request: pytest.FixtureRequest
) -> None:
    directory = request.getfixturevalue(fixture) if fixture else None
    engine = engine_for(domain_name, directory)
    text = export_methods(engine.methods, engine.domain.kb)
    assert set(every_tree_instantiates(engine, text)) == set(engine.methods.labels())


def test_the_documented_lesson_loads_in_the_factory(sorting_methods: Path) -> None:
    engine = engine_for("tabletop", sorting_methods)
    text = (REPO / "docs" / "put_away.btcpp.xml").read_text(encoding="utf-8")
    assert "put_away" in every_tree_instantiates(engine, text)


SCENARIOS = [
    ("tabletop", "sort.txt", "examples"),
    ("tabletop", "sort_again.txt", "sorting_methods"),
    ("patrol", "patrol_again.txt", "patrol_methods"),
    ("bell", "ring.txt", None),
    ("bell", "ring_unlocked.txt", None),
    ("bell", "ring_jammed.txt", None),
    ("bell", "ring_unreachable.txt", None),
]


def methods_of(fixture: str | None, request: pytest.FixtureRequest) -> Path | None:
    if fixture == "examples":
        return EXAMPLE_METHODS
    return request.getfixturevalue(fixture) if fixture else None


@pytest.mark.parametrize(("domain_name", "script", "fixture"), SCENARIOS)
def test_every_instruction_of_the_scenarios_loads_in_the_factory(
    domain_name: str, script: str, fixture: str | None, request: pytest.FixtureRequest
) -> None:
    directory = methods_of(fixture, request)
    session = RecordingSession.open(make_domain(domain_name), None)
    if directory is not None:
        for method in MethodStore(directory).load().methods:
            session.methods.add(method)
    list(record(session, turns(domain_name, script), 20_000))
    assert session.exported and not session.unexported
    engine = engine_for(domain_name, directory)
    for _, text in session.exported:
        assert "Main" in every_tree_instantiates(engine, text)


@pytest.mark.parametrize(("domain_name", "script", "fixture"), SCENARIOS)
def test_scenarios_end_in_the_same_world_on_bt_cpp(
    domain_name: str, script: str, fixture: str | None, request: pytest.FixtureRequest
) -> None:
    run = replay(domain_name, turns(domain_name, script), methods_of(fixture, request))
    assert run.jobs == run.btcpp.loaded and not run.unexported
    assert run.same_world, "\n".join(run.differences())
    assert run.lingua_ticks == run.btcpp.ticks
    # the same world is a finished one, not two runs that both did nothing
    state, facts = run.btcpp.state, run.btcpp.state["relations"]
    if domain_name == "tabletop":
        where = {r[1]: r[2] for r in facts if r[0] == "in"}
        colours = {o["id"]: o["attributes"].get("color") for o in state["objects"]}
        assert where and all(
            {"red": "bin", "blue": "box"}[colours[b]] == p for b, p in where.items()
        )
    elif script == "patrol_again.txt":
        assert state["time_s"] >= 1800
    elif script in ("ring.txt", "ring_unlocked.txt"):
        assert ["rung", "bell"] in facts and run.btcpp.plans == 1
    else:  # jammed brakes, a bell off the map: nothing rings, and the engine says why
        assert ["rung", "bell"] not in facts and run.btcpp.said


CONFORMANCE = REPO / "tests" / "conformance" / "scripts"


@pytest.mark.parametrize("script", ["again.txt", "times_definite_repeats.txt"])
def test_a_call_asked_for_again_does_its_work_on_bt_cpp_too(script: str) -> None:
    """ "put the red block in the bin again" / "... twice": lingua does the work again although
    its effects hold; so does BT.CPP (redo="true" on the call), in the same simulated time."""
    lines = (CONFORMANCE / "tabletop" / script).read_text(encoding="utf-8").splitlines()
    run = replay("tabletop", read_script(lines), EXAMPLE_METHODS)
    assert run.same_world, "\n".join(run.differences())
    assert run.lingua_ticks == run.btcpp.ticks and run.btcpp.state["time_s"] > 12  # two puts


HOUSEHOLD = pytest.mark.skipif(
    not (default_data_dir() / "domainKnowledge.pddl").is_file(),
    reason="the VEIL-500 data (../shared/data/veil500) is not beside the repo",
)


@HOUSEHOLD
def test_the_household_library_loads_and_boiling_water_replays() -> None:
    """The household's 210 methods (its own actions and the shipped library) load and build; the
    boil_water scenario ends in the same world on BT.CPP (make_ramen does not: the water is
    grounded by a leaf, without the parameter's type, docs/interop.md)."""
    engine = engine_for("household", None)
    text = export_methods(engine.methods, engine.domain.kb)
    assert len(every_tree_instantiates(engine, text)) == len(list(engine.methods)) > 150
    run = replay("household", turns("household", "boil_water.txt"))
    assert run.same_world, "\n".join(run.differences())
    assert run.lingua_ticks == run.btcpp.ticks and run.jobs == 1
    assert (
        "hot"
        in next(o for o in run.btcpp.state["objects"] if o["id"] == "kettle")["attributes"][
            "states"
        ]
    )
    ramen = replay("household", turns("household", "make_ramen.txt"))
    assert not ramen.same_world


def test_a_script_that_teaches_does_not_replay_and_says_why() -> None:
    run = replay("patrol", turns("patrol", "go_to.txt"))
    assert any("I don't know how to go to the lounge" in why for why in run.unexported)
    assert not run.same_world


def test_a_question_is_not_replayed_the_bt_cpp_job_fails_instead() -> None:
    """ "pick up the block" with two blocks: lingua asks "which block?"; BT.CPP cannot ask, so its
    leaves fail (the next instruction then does the work by planning: not counted as a replay)."""
    run = replay("tabletop", turns("tabletop", "ambiguity.txt"), EXAMPLE_METHODS)
    assert any("can't tell them apart" in said for said in run.btcpp.said)


def test_a_replay_is_recorded_as_a_groot2_btlog(tmp_path: Path) -> None:
    log = tmp_path / "ring.btlog"
    run = replay("bell", turns("bell", "ring.txt"), btlog=log)
    plan = tmp_path / "ring.plan1.btlog"  # the plan the Preconditions found, a tree of its own
    assert run.btcpp.btlogs == [log, plan] and plan.read_bytes().startswith(b"BTCPP4")
    data = log.read_bytes()
    assert data.startswith(b"BTCPP4-FileLogger2") and b'<root BTCPP_format="4">' in data
    assert len(data) > 1000  # the tree, then the transitions of every tick


def test_python_leaves_cannot_take_ports_which_is_why_names_carry_the_data() -> None:
    engine = engine_for("tabletop", None)
    engine.load(
        '<root BTCPP_format="4"><BehaviorTree ID="t"><MoveTo target="bin"/></BehaviorTree></root>'
    )
    with pytest.raises(RuntimeError, match=r"a port with name \[target\]"):
        engine.job("t")


def test_every_custom_node_type_of_the_registry_runs_on_the_engine() -> None:
    from lingua_bt.interop import model

    engine = engine_for("bell", None)
    custom = {t.id for t in model.NODE_TYPES.values() if not t.builtin}
    leaves = {model.leaf_id(m.primitive or "") for m in engine.methods if m.primitive}
    assert set(engine.implementations()) == custom | leaves
