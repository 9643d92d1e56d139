"""The café domain: built from its description, named as people say, primitives that take time."""

from __future__ import annotations

from pathlib import Path

import pytest
from py_trees.common import Status

from lingua_bt.domains.cafe import Cafe
from lingua_bt.domains.cafe import spec as cafe_spec
from lingua_bt.domains.cafe.names import split_name
from lingua_bt.errors import UsageError
from lingua_bt.frames import Cardinality, ObjectFrame, Ref, Relation, Task
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.root import LinguaRoot
from lingua_bt.trees.runtime import Runtime
from lingua_bt.trees.subtree import Subtree

pytestmark = pytest.mark.usefixtures("cafe_spec_path")

SMALL = """[Condition Predicates]
RobotNear_<items_place>, On_<items>_<place>, Holding_<items>, Exists_<makable>

[Objects]
<items>=['Tea', 'Scone', 'Scone']
<place>=['Counter', 'Table7']
<makable>=['Tea']
<items_place>=<items>+<place>

[Few-shot Demonstrations]
Instruction: A scone for table seven, please.
On_Scone_Table7
"""


@pytest.fixture(scope="module")
def cafe() -> Cafe:
    return Cafe()


def test_the_cafe_is_what_its_description_says(tmp_path: Path) -> None:
    (tmp_path / cafe_spec.FILE).write_text(SMALL, encoding="utf-8")
    small = Cafe(spec_path=tmp_path)
    assert {t.id for t in small.kb.things()} == {
        "Tea",
        "Scone",
        "Counter",
        "Table7",
        "robot",
        "customer",
    }
    assert small.spec.objects["items"] == ("Tea", "Scone")  # a repeated name is one object
    assert small.spec.demonstrations[0].goal == "On_Scone_Table7"
    assert not small.kb.holds("Exists", "Tea") and small.kb.holds("Exists", "Scone")
    assert small.kb.holds("On", "Scone", "Counter")  # no bar: items start on the first place
    labels = {str(m) for m in small.primitives()}
    assert "make(x: thing)" in labels and "turn_on(x: appliance)" not in labels  # no Active_


def test_a_missing_description_is_a_clear_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv(cafe_spec.ENV, str(tmp_path / "nowhere"))
    with pytest.raises(UsageError) as err:
        Cafe()
    assert cafe_spec.ENV in err.value.message and "domain_spec.txt" in err.value.message
    (tmp_path / "bad.txt").write_text("[Objects]\n<items>=['A'\n", encoding="utf-8")
    with pytest.raises(UsageError):
        cafe_spec.load(tmp_path / "bad.txt")


def test_spec_names_split_into_words_and_a_number() -> None:
    assert split_name("WindowTable5") == (["window", "table"], "5")
    assert split_name("ADMilk") == (["ad", "milk"], None)
    assert split_name("VIPLounge") == (["vip", "lounge"], None)
    assert split_name("Bar2") == (["bar"], "2")


def frame(
    noun: str, *adjectives: str, label: str | None = None, by: str | None = None, the: bool = True
) -> ObjectFrame:
    relations = (Relation("by", ObjectFrame(by)),) if by else ()
    return ObjectFrame(noun, adjectives, "the" if the else "a", relations=relations, label=label)


@pytest.mark.parametrize(
    "description, things",
    [
        (frame("table", label="2"), ("Table2",)),
        (frame("table", label="5"), ("WindowTable5",)),  # the only table numbered 5
        (frame("table", label="5", by="window"), ("WindowTable5",)),
        (frame("table", by="window"), ("WindowTable6", "WindowTable4", "WindowTable5")),
        (frame("bar"), ("Bar",)),  # not Bar2, and not a cake (WordNet: "a bar of soap")
        (frame("bar", label="1"), ("Bar",)),
        (frame("bar counter"), ("Bar",)),
        (frame("coffee area"), ("CoffeeStation",)),
        (frame("yoghurt"), ("Yogurt",)),
        (frame("latte"), ("Coffee",)),
        (frame("crisps"), ("Chips",)),
        (frame("drink", "soft"), ("Softdrink",)),
        (frame("milk", "hot"), ("Milk",)),  # "hot" names nothing here: it only describes
        (frame("table", "quiet", label="8"), ("QuietTable8",)),
        (frame("mug", the=False), ("Mug",)),
        (frame("coconut milk"), ("CocountMilk",)),  # the spec's spelling, from the alias file
    ],
)
def test_descriptions_name_the_things_people_mean(
    cafe: Cafe, description: ObjectFrame, things: tuple[str, ...]
) -> None:
    assert cafe.names.match(description) == things


def test_the_mugs_are_the_mugs(cafe: Cafe) -> None:
    plural = ObjectFrame("mug", (), "the", cardinality=Cardinality("all", None))
    assert cafe.names.match(plural) == ("Mugs",)


def test_the_picture_is_the_places(cafe: Cafe) -> None:
    regions = cafe.regions()
    assert set(regions) == set(cafe.spec.objects["place"])
    (x0, y0), (x1, y1) = cafe.bounds()
    assert all(x0 <= c[0] <= x1 and y0 <= c[1] <= y1 for c, _, _ in regions.values())
    assert len({c for c, _, _ in regions.values()}) == len(regions)  # no two in one spot


def run(cafe: Cafe, label: str, *args: str, ticks: int = 400) -> tuple[str, list[str]]:
    """Run one method call on a fresh tree; (final status, what the robot said)."""
    said: list[str] = []
    runtime = Runtime(
        cafe.kb, MethodRegistry(cafe.primitives()), cafe.clock, cafe.action, said.append
    )
    root = LinguaRoot(
        on_finish=lambda job, status: said.append(f"{status.name}: {job.feedback_message}")
    )
    root.setup(runtime=runtime)
    root.push(Subtree(Task(label, label, None, tuple(Ref((a,), a) for a in args))), runtime)
    for _ in range(ticks):
        root.tick_once()
        cafe.step()
        if root.idle:
            break
    return said[-1].split(":")[0] if said else "RUNNING", said


def test_primitives_take_several_ticks_and_need_what_they_say() -> None:
    cafe = Cafe()
    cafe.directive("@place robot Table1")
    status, said = run(cafe, "pick_up", "Tray")  # the tray is on a bar counter, far away
    assert status == "FAILURE" and "RobotNear(Tray)" in said[-1]  # its precondition
    assert not cafe.kb.holds("Holding", "Tray")
    start = cafe.clock.now()
    for step in (
        ("drive_to", "Tray"),
        ("pick_up", "Tray"),
        ("drive_to", "Table2"),
        ("put_on", "Tray", "Table2"),
    ):
        status, said = run(cafe, *step)
        assert status == "SUCCESS", said
    assert cafe.kb.holds("On", "Tray", "Table2") and not cafe.kb.holds("Holding", "Tray")
    assert cafe.clock.now() - start > 5.0  # driving across the café takes seconds
    status, said = run(cafe, "make", "Coffee")
    assert status == "FAILURE"  # not at the coffee station
    assert run(cafe, "drive_to", "Coffee")[0] == "SUCCESS"  # where the coffee is made
    assert run(cafe, "make", "Coffee")[0] == "SUCCESS"
    assert cafe.kb.holds("Exists", "Coffee") and cafe.kb.holds("On", "Coffee", "CoffeeStation")


def test_driving_stops_where_the_robot_is_when_cancelled() -> None:
    cafe = Cafe()
    drive = cafe.action("drive_to", ["Exit"])
    drive.setup(
        runtime=Runtime(cafe.kb, MethodRegistry(cafe.primitives()), cafe.clock, cafe.action)
    )
    start = cafe.kb["robot"].position
    for _ in range(3):
        drive.tick_once()
        cafe.step()
    drive.stop(Status.INVALID)
    here = cafe.kb["robot"].position
    for _ in range(5):
        cafe.step()
    assert cafe.kb["robot"].position == here != start
    assert cafe.kb["robot"].attributes["moving"] is False


def test_state_directives_set_spec_atoms_by_hand() -> None:
    cafe = Cafe()
    cafe.directive("@state Active_AC ~Closed_Curtain On_Cake_Table3 Holding_Straw")
    kb = cafe.kb
    assert (
        kb.holds("Active", "AC")
        and kb.holds("On", "Cake", "Table3")
        and kb.holds("Holding", "Straw")
    )
    assert not kb.holds("On", "Straw", "Bar") and not kb.holds("On", "Straw", "Bar2")
    cafe.directive("@state RobotNear_Exit")
    assert kb.holds("RobotNear", "Exit") and kb.holds("RobotNear", "Straw")  # it is carried
    for bad in ("@state On_Table3_Cake", "@state Fly_Bar", "@state Coffee", "@place robot Moon"):
        with pytest.raises(UsageError):
            cafe.directive(bad)
