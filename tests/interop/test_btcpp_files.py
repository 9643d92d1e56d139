"""BehaviorTree.CPP v4 files: what the exporter writes, what the importer reads back or refuses."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

import pytest

from lingua_bt import frames as f
from lingua_bt.domains import make_domain
from lingua_bt.domains.base import Domain
from lingua_bt.interop import model
from lingua_bt.interop.export import ExportError, export_methods, export_tree
from lingua_bt.interop.importer import ImportProblem, import_file
from lingua_bt.interop.names import parse_description
from lingua_bt.language.parser import parse
from lingua_bt.memory.method import Method, Parameter
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.memory.store import MethodStore
from lingua_bt.trees.compiler import compile_frame

REPO = Path(__file__).resolve().parents[2]
EXAMPLE_METHODS = REPO / "src" / "lingua_bt" / "examples" / "tabletop" / "methods"


def library(domain: Domain, directory: Path | None) -> MethodRegistry:
    methods = MethodRegistry(domain.primitives())
    for method in MethodStore(directory).load().methods if directory else []:
        methods.add(method)
    return methods


def round_trip(text: str, domain: Domain) -> tuple[list[Method], str]:
    """Import a file against the domain's primitives, export what came in again."""
    imported = import_file(text, MethodRegistry(domain.primitives()))
    again = MethodRegistry(domain.primitives())
    for method in imported.methods:
        again.add(method)
    return imported.methods, export_methods(again, domain.kb)


def test_put_away_exports_as_documented(sorting_methods: Path) -> None:
    """docs/put_away.btcpp.xml is the file of the block-sorting lesson (a golden: regenerate it
    with ``lingua export --method put_away`` after teach_sort.txt when the mapping changes)."""
    domain = make_domain("tabletop")
    methods = library(domain, sorting_methods)
    text = export_methods(methods, domain.kb, methods.overloads("put_away"))
    assert text == (REPO / "docs" / "put_away.btcpp.xml").read_text(encoding="utf-8")


def test_a_method_is_one_tree_with_effects_preconditions_and_calls(sorting_methods: Path) -> None:
    domain = make_domain("tabletop")
    methods = library(domain, sorting_methods)
    root = ET.fromstring(export_methods(methods, domain.kb, methods.overloads("put_away")))
    assert root.get("BTCPP_format") == "4"
    trees = {t.get("ID"): t for t in root.iter("BehaviorTree")}
    assert set(trees) == {"put_away", "pick_up", "put_in", "open", "close", "move_to"}
    put_away = trees["put_away"][0]
    # put_away needs nothing its first step (pick_up) does not provide: no Preconditions node
    assert [c.tag for c in put_away] == ["SubTree", "Fallback", "Fallback"]
    guard = put_away[1]
    assert [c.tag for c in guard] == ["Inverter", "SubTree"]
    assert guard[0][0].get("name") == 'Assert("{x}", "red")'
    assert guard[1].attrib == {"ID": "put_in", "x": "{x}", "y": "the bin"}
    assert trees["move_to"][0].tag == "MoveTo"  # a primitive acts whenever called: no Effects
    assert [c.tag for c in trees["pick_up"][0]][:1] == ["Effects"]
    declared = {e.get("ID"): e for e in root.find("TreeNodesModel") or []}
    custom = {t.id for t in model.NODE_TYPES.values() if not t.builtin and t.kind != "SubTree"}
    assert custom | {"MoveTo", "Open", "Close", "See", "Stop"} <= set(declared)
    port = declared["MoveTo"].find("input_port")
    assert port is not None and port.attrib == {
        "name": "target",
        "type": "thing",
        "default": "{target}",
    }
    assert [p.get("name") for p in declared["put_in"].iter("input_port")] == ["x", "y", "redo"]


@pytest.mark.parametrize(
    ("domain_name", "fixture"),
    [
        ("tabletop", "sorting_methods"),
        ("tabletop", None),
        ("patrol", "patrol_methods"),
        ("bell", None),
    ],
)
def test_export_import_export_is_identical(
    domain_name: str, fixture: str | None, request: pytest.FixtureRequest
) -> None:
    domain = make_domain(domain_name)
    directory = request.getfixturevalue(fixture) if fixture else None
    first = export_methods(library(domain, directory), domain.kb)
    methods, second = round_trip(first, domain)
    assert second == first
    expected = {m.label for m in MethodStore(directory).load().methods} if directory else set()
    assert {m.label for m in methods} == expected


def test_the_shipped_example_methods_round_trip() -> None:
    domain = make_domain("tabletop")
    first = export_methods(library(domain, EXAMPLE_METHODS), domain.kb)
    methods, second = round_trip(first, domain)
    assert second == first
    assert sorted(m.signature for m in methods) == [
        "pick_up(x: block)",
        "put_in(x: block, y: container)",
    ]


@pytest.mark.parametrize(
    "instruction",
    [
        "whenever you see a block on the table put it away",
        "when you see a red block pick it up",
        "pick up the red block and put it in the bin",
        "repeatedly pick up the block",
        "pick up the block three times",
        "while the gripper is open move home",
        "move home until the gripper is open",
        "move home for 30 seconds",
        "if the block is red put it in the bin otherwise put it in the box",
        "do not pick up the red block",
        "the block is red",
    ],
)
def test_instructions_export_their_main_tree(instruction: str, sorting_methods: Path) -> None:
    domain = make_domain("tabletop")
    methods = library(domain, sorting_methods)
    frame = parse(instruction).frame
    assert frame is not None
    root = ET.fromstring(export_tree(compile_frame(frame), methods, domain.kb))
    assert root.get("main_tree_to_execute") == "Main"
    # every node of every tree is BT.CPP's own or declared in the file's model (Groot2 needs it)
    model_root = root.find("TreeNodesModel")
    assert model_root is not None
    declared = {e.get("ID") for e in model_root}
    builtin = {t.id for t in model.NODE_TYPES.values() if t.builtin}
    used = {e.tag for tree in root.iter("BehaviorTree") for e in tree.iter()} - {"BehaviorTree"}
    assert used <= builtin | declared
    called = {e.get("ID") for e in root.iter("SubTree") if e.get("ID")}
    assert called <= {t.get("ID") for t in root.iter("BehaviorTree")} & declared


def calls_of(root: ET.Element, tree_id: str) -> list[tuple[str, str | None]]:
    """Each call a tree makes, in order: the callee and its redo attribute."""
    tree = next(t for t in root.iter("BehaviorTree") if t.get("ID") == tree_id)
    return [(c.get("ID", ""), c.get("redo")) for c in tree.iter("SubTree")]


@pytest.mark.parametrize(
    ("instruction", "redo"),
    [
        ("put the red block in the bin", None),
        ("put the red block in the bin again", "true"),
        ("put the red block in the bin twice", "true"),
        ("repeatedly put the red block in the bin", "true"),
        ("put the red block in the bin for 30 seconds", "true"),
        ("while the gripper is open put the red block in the bin", "true"),
    ],
)
def test_a_call_a_loop_repeats_or_again_does_its_work_although_its_effects_hold(
    instruction: str, redo: str | None
) -> None:
    """lingua skips a taught call whose effects hold, unless the person asked for it again (a
    loop's body, "again": ``Subtree.redo``); on BT.CPP the call says redo="true", which turns the
    callee's Effects skip off (``_failureIf``). Calls inside the method are not repeated calls."""
    domain = make_domain("tabletop")
    frame = parse(instruction).frame
    assert frame is not None
    text = export_tree(compile_frame(frame), library(domain, EXAMPLE_METHODS), domain.kb)
    root = ET.fromstring(text)
    assert calls_of(root, "Main") == [("put_in", redo)]
    assert ("pick_up", None) in calls_of(root, "put_in")
    effects = root.find("BehaviorTree[@ID='put_in']/Fallback/Effects")
    assert effects is not None and effects.get("_failureIf") == "redo==true"
    ports = root.findall("TreeNodesModel/SubTree[@ID='put_in']/input_port")
    assert [(p.get("name"), p.get("default")) for p in ports] == [
        ("x", None),
        ("y", None),
        ("redo", "false"),
    ]


def test_a_repeated_call_reads_back_as_again_outside_a_loop() -> None:
    domain = make_domain("tabletop")
    methods = library(domain, EXAMPLE_METHODS)
    put_in = f.Task("put_in", "put", None, (f.Param("x"), parse_description("the bin")))
    again = replace(put_in, adverbs=("again",))
    body = f.Sequence((put_in, again, f.Repeat(2, put_in), f.Repeat(2, again)))
    methods.add(Method("tidy", (Parameter("x", "block"),), (), (), body=body))
    first = export_methods(methods, domain.kb, methods.overloads("tidy"))
    redo = [r for _, r in calls_of(ET.fromstring(first), "tidy")]
    assert redo == [None, "true", "true", "true"]
    imported = import_file(first, MethodRegistry(domain.primitives())).methods
    again_known = library(domain, None)
    for method in imported:
        again_known.add(method)
    assert export_methods(again_known, domain.kb, again_known.overloads("tidy")) == first
    (tidy,) = [m for m in imported if m.label == "tidy"]
    # "again" inside a loop says nothing more: a loop's calls always do their work
    assert tidy.body == f.Sequence((put_in, again, f.Repeat(2, put_in), f.Repeat(2, put_in)))


def test_a_trigger_writes_its_referent_and_its_body_reads_it(sorting_methods: Path) -> None:
    domain = make_domain("tabletop")
    frame = parse("whenever you see a block on the table put it away").frame
    assert frame is not None
    text = export_tree(compile_frame(frame), library(domain, sorting_methods), domain.kb)
    main = ET.fromstring(text).find("BehaviorTree")
    assert main is not None
    repeat = main[0]
    assert (repeat.tag, repeat.get("num_cycles")) == ("Repeat", "-1")
    wait, recover, pause = repeat[0]
    assert wait.get("name") == 'Subtree("see", "a block on the table") -> {it}'
    assert recover[0].attrib == {"ID": "put_away", "x": "{it}"}
    assert recover[1].get("name") == "{it}" and pause.tag == "NextTick"


def test_an_unknown_task_is_refused_or_kept_as_a_failing_leaf() -> None:
    domain = make_domain("tabletop")
    frame = parse("dance with the block").frame
    assert frame is not None
    methods = MethodRegistry(domain.primitives())
    with pytest.raises(ExportError, match="I don't know how to dance"):
        export_tree(compile_frame(frame), methods, domain.kb)
    lenient = export_tree(compile_frame(frame), methods, domain.kb, strict=False)
    assert "<UnknownTask" in lenient


def test_a_method_that_calls_itself_cannot_be_exported() -> None:
    domain = make_domain("tabletop")
    methods = MethodRegistry(domain.primitives())
    methods.add(Method.from_dict({"label": "spin", "steps": ["open(gripper)", "spin()"]}))
    with pytest.raises(ExportError, match=r"spin calls itself \(spin → spin\)"):
        export_methods(methods, domain.kb, methods.overloads("spin"))


# --- import: the errors ----------------------------------------------------------------------
def tabletop_file(body: str, trees: str = "", model_entries: str = "") -> str:
    return f"""<?xml version="1.0"?>
<root BTCPP_format="4">
  <BehaviorTree ID="tidy">
    {body}
  </BehaviorTree>{trees}
  <TreeNodesModel>
    <SubTree ID="tidy"><input_port name="x" type="block"/></SubTree>{model_entries}
  </TreeNodesModel>
</root>
"""


def refused(text: str) -> str:
    with pytest.raises(ImportProblem) as caught:
        import_file(text, MethodRegistry(make_domain("tabletop").primitives()), "tidy.xml")
    return caught.value.message


def test_a_file_drawn_by_hand_becomes_a_method() -> None:
    text = tabletop_file(
        """<Sequence>
      <SubTree ID="move_to" target="{x}"/>
      <Fallback>
        <Inverter><Check name='Assert("{x}", "red")'/></Inverter>
        <SubTree ID="move_to" target="the bin"/>
      </Fallback>
      <Repeat num_cycles="2"><SubTree ID="open" g="your gripper"/></Repeat>
    </Sequence>"""
    )
    imported = import_file(text, MethodRegistry(make_domain("tabletop").primitives()))
    (method,) = imported.methods
    assert method.signature == "tidy(x: block)"
    assert method.body is not None and method.body.type == "sequence"
    assert [c.type for c in method.body.children] == ["task", "if", "repeat"]  # type: ignore[attr-defined]


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("<Dance/>", "tidy.xml line 4: unknown node <Dance>"),
        (
            '<SubTree ID="move_to"/>',
            "line 4: the call of move_to leaves out its parameter 'target'",
        ),
        (
            '<SubTree ID="move_to" target="{x}" speed="2"/>',
            "line 4: move_to has no parameter 'speed'",
        ),
        ('<SubTree ID="fly" to="{x}"/>', "line 4: the call of 'fly': no tree in the file"),
        ("<Repeat><MoveTo/></Repeat>", "line 4: <Repeat> is missing its port 'num_cycles'"),
        ('<Sequence><Check name="red"/></Sequence>', "line 4: <Check> name: expected '('"),
        ('<Check name=\'Assert("{z}", "red")\'/>', "line 4: {z} is not a parameter of tidy"),
        ("<Inverter/>", "line 4: <Inverter> takes 1 child node(s), not 0"),
        ('<MoveTo target="{x}"/>', "line 4: <MoveTo> has no port 'target'"),
        ('<Sequence _skipIf="x"><MoveTo/></Sequence>', "uses _skipIf"),
        (
            '<Fallback><Effects name="on({x}, table)" _failureIf="x"/><MoveTo/></Fallback>',
            "uses _failureIf",
        ),
        ('<SubTree ID="move_to" target="{x}" redo="yes"/>', 'redo is "true" or "false"'),
        ('<Action ID="MoveTo"/>', 'write <MoveTo/> rather than <Action ID="...">'),
        ("<MoveTo/>", "the robot's action move_to takes target, not what tidy declares"),
        ("<Check/>", "<Check> needs a name: its condition"),
        ("<ReactiveSequence><MoveTo/></ReactiveSequence>", "<ReactiveSequence> can't stand here"),
    ],
)
def test_bad_files_are_refused_with_the_line(body: str, message: str) -> None:
    assert message in refused(tabletop_file(body))


def test_trees_that_call_each_other_in_a_circle_are_refused() -> None:
    text = tabletop_file(
        '<SubTree ID="wipe" x="{x}"/>',
        trees='\n  <BehaviorTree ID="wipe"><SubTree ID="tidy" x="{x}"/></BehaviorTree>',
        model_entries='<SubTree ID="wipe"><input_port name="x"/></SubTree>',
    )
    assert "line 6: the trees call each other in a circle (tidy → wipe → tidy)" in refused(text)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "<root BTCPP_format='4'><BehaviorTree ID='a'>",
            "not well-formed XML: no element found at line 1",
        ),
        ("<root BTCPP_format='3'/>", 'not a BehaviorTree.CPP v4 file (BTCPP_format="3"'),
        ("<tree/>", "the top element is <tree>"),
        ("<root BTCPP_format='4'/>", "there is no <BehaviorTree> in it"),
        (
            "<root BTCPP_format='4'><BehaviorTree ID='a'/></root>",
            "the tree a must have exactly one root node",
        ),
    ],
)
def test_files_that_are_not_bt_cpp_v4_are_refused(text: str, message: str) -> None:
    assert message in refused(text)


def test_a_method_may_not_replace_one_of_the_robots_actions() -> None:
    text = """<root BTCPP_format="4"><BehaviorTree ID="open">
      <SubTree ID="close" g="{g}"/></BehaviorTree>
      <TreeNodesModel><SubTree ID="open"><input_port name="g" type="gripper"/></SubTree>
      </TreeNodesModel></root>"""
    assert "open would replace the robot's own action open" in refused(text)


def test_every_node_type_is_in_the_mapping_table() -> None:
    table = (REPO / "docs" / "interop.md").read_text(encoding="utf-8")
    missing = [t for t in model.NODE_TYPES if f"`{t}`" not in table]
    assert not missing, missing


@pytest.mark.parametrize(
    ("instruction", "reactive"),
    [
        ("drive to the office until you leave the kitchen", True),
        ("drive to the kitchen and the lounge until you reach the hallway", True),
        ("drive to the office until you are at the office", False),  # a state: between runs
    ],
)
def test_an_until_an_event_is_watched_on_every_tick(instruction: str, reactive: bool) -> None:
    """lingua halts the run under way the moment the event happens; so does BT.CPP's
    ReactiveFallback, which ticks the Check before the loop on every tick. As a method body
    it reads back as the same until and writes the same file."""
    domain = make_domain("patrol")
    frame = parse(instruction).frame
    assert frame is not None
    methods = MethodRegistry(domain.primitives())
    root = ET.fromstring(export_tree(compile_frame(frame), methods, domain.kb))
    main = next(t for t in root.iter("BehaviorTree") if t.get("ID") == "Main")[0]
    assert (main.tag == "ReactiveFallback") == reactive and main.get("name") == "Until"
    methods.add(Method("rove", (), (), (), body=frame))
    first = export_methods(methods, domain.kb)
    imported, second = round_trip(first, domain)
    assert second == first and isinstance(imported[0].body, f.Until)
