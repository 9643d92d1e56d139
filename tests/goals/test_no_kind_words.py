"""A quantifier read as a thing ("nothing", "anything") is named as a word, not as a kind."""

from __future__ import annotations

import pytest

from lingua_bt import messages


@pytest.mark.parametrize("word", ["all", "anything", "nothing", "everything"])
def test_quantifier_words_are_not_called_things(word: str) -> None:
    for line in (messages.cannot_see(word), messages.no_such_thing("bring", word)):
        assert f"'{word}'" in line and f"a {word}" not in line and f"no {word}" not in line
        assert f"an {word}" not in line


def test_a_real_kind_is_still_one_the_robot_cannot_see() -> None:
    assert messages.cannot_see("apple") == "I can't see an apple."
    assert messages.no_such_thing("bring", "shelf") == "I can't bring that: there is no shelf here."
