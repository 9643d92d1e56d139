"""Directives are checked against what each domain declares, and cost bounded work (issue 10)."""

from __future__ import annotations

import pytest

from lingua_bt.domains import DOMAINS, make_domain
from lingua_bt.domains.base import MAX_ADVANCE_STEPS
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.errors import UsageError


def refused(domain, line: str) -> str:  # type: ignore[no-untyped-def]
    with pytest.raises(UsageError) as caught:
        domain.directive(line)
    return caught.value.message


@pytest.mark.parametrize("duration", ["infs", "nans", "-5s", "1e400s", "-infs", "soon", "5 s"])
def test_advance_refuses_what_is_not_a_finite_forward_duration(duration: str) -> None:
    arm = Tabletop()
    message = refused(arm, f"@advance {duration}")
    assert "duration" in message.lower() or "Usage: @advance" in message
    assert arm.clock.now() == 0.0


def test_a_huge_advance_is_refused_and_a_long_one_costs_bounded_steps() -> None:
    arm = Tabletop()
    assert "too long" in refused(arm, "@advance 1e9s")  # the repro: ~10^10 steps before
    steps = 0
    real_step = arm.step

    def counting(dt: float | None = None) -> None:
        nonlocal steps
        steps += 1
        real_step(dt)

    arm.step = counting  # type: ignore[method-assign]
    arm.directive("@advance 30d")  # a month: far more ticks than the bound, same work
    assert steps == MAX_ADVANCE_STEPS
    assert arm.clock.now() == pytest.approx(30 * 86400)
    arm.directive("@advance 1.5s")  # short ones keep their tick resolution
    assert steps == MAX_ADVANCE_STEPS + 15


@pytest.mark.parametrize(
    ("line", "words"),
    [
        ("@spawn block in=box", ["unknown option 'in'", "valid options: at, color, on"]),
        ("@spawn block color=", ["color= needs a value"]),
        ("@spawn block color=red color=blue", ["given twice"]),
        ("@spawn block at=nan,nan", ["finite"]),
        ("@spawn block at=inf,0", ["finite"]),
        ("@spawn block at=1e999,1", ["finite"]),
        ("@spawn block at=1,2,3", ["x,y"]),
        ("@spawn block on=moon", ["table, bin, box"]),
        ("@spawn block color=<b>", ["plain word"]),
        ("@@spawn block", ["Bad directive name"]),
        ("@spawn cube", ["Usage: @spawn block"]),
        ("@", ["Empty directive"]),
        ("@fly away", ["Unknown directive @fly", "@advance", "@spawn"]),
        ('@spawn "unclosed', ["Bad directive"]),
    ],
)
def test_spawn_refuses_what_the_domain_does_not_declare(line: str, words: list[str]) -> None:
    arm = Tabletop()
    message = refused(arm, line)
    for word in words:
        assert word in message, message
    assert not arm.kb.things("block")  # nothing half-made


def test_a_comment_may_follow_a_directive() -> None:
    arm = Tabletop()
    note = arm.directive("@spawn block color=red on=bin   # one for the bin")
    assert note == "(a red block appears on the bin)"
    (block,) = arm.kb.things("block")
    assert block.attributes == {"color": "red"}
    assert arm.kb.holds("in", block.id, "bin")


@pytest.mark.parametrize("name", sorted(DOMAINS))
def test_every_domain_refuses_options_it_does_not_take(name: str) -> None:
    domain = make_domain(name)
    assert "unknown option" in refused(domain, "@advance 1s speed=2")
    for directive in domain.directives:
        if directive != "advance":
            assert "unknown option" in refused(domain, f"@{directive} x bogus=1")


def test_place_takes_finite_coordinates_only() -> None:
    patrol = make_domain("patrol")
    for bad in ("nan 1", "1 inf", "1e400 2"):
        assert "finite" in refused(patrol, f"@place robot {bad}")
    patrol.directive("@place robot 2 4.8")
    assert patrol.kb["robot"].position[:2] == (2.0, 4.8)
