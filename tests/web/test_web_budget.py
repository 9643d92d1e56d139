"""The viewer's real-time loop follows the script runner's rule: work that never settles is
stopped after the tick budget, and the robot says so; a trigger keeps waiting."""

from __future__ import annotations

from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.interfaces.web.robot import ServedRobot


def test_an_endless_job_is_stopped_after_the_budget_and_the_robot_says_so() -> None:
    robot = ServedRobot(Session(Tabletop()), max_ticks=30)
    robot.say("whenever you see a block on the table move home")
    robot.say("keep moving to the bin and the box")
    for _ in range(40):
        robot.step()
    said = [line.text for line in robot.session.transcript if line.speaker == "R"]
    assert said == [
        "I stopped moving to the bin and the box after 30 ticks: "
        "you asked me to keep going until you tell me to stop."
    ]
    assert len(robot.session.root.children) == 1  # the trigger is still waiting
    assert robot.session.root.idle
