"""What the web viewer gets to draw a home from above: the plane, places, states, the robot."""

from __future__ import annotations

from lingua_bt.domains.household import Household
from lingua_bt.interfaces.web.snapshot import world_json


def test_the_room_is_drawn_on_the_ground_plane(kitchen: Household) -> None:
    world = world_json(kitchen)
    assert world["axes"] == [0, 2] and world["domain"] == "household"
    objects = {o["id"]: o for o in world["objects"]}
    assert objects["water"]["attributes"]["placed"] is False  # a content has no place
    assert objects["sinkknob"]["attributes"]["placed"] is False  # nor has a knob
    assert "placed" not in objects["robot"]["attributes"]
    assert "sink" in world["regions"] and "mug_1" not in world["regions"]
    (x0, z0), (x1, z1) = world["bounds"]
    assert x0 < objects["mug_1"]["position"][0] < x1 and z0 < objects["mug_1"]["position"][2] < z1


def test_states_and_hands_are_in_the_picture(kitchen: Household) -> None:
    w = kitchen.world
    for step in ("moveto Kettle", "grasp Kettle", "moveto Fridge", "press FridgeButton"):
        assert w.run(step.split()[0], step.split()[1:]).ok
    objects = {o["id"]: o for o in world_json(kitchen)["objects"]}
    assert "filled with water" in objects["kettle"]["attributes"]["states"]
    assert objects["robot"]["attributes"]["holding"] == ["kettle"]
    assert objects["kettle"]["name"] == "Kettle"
