"""Scoring against the gold sets: strict, every item counted, "not a command" included."""

from __future__ import annotations

from lingua_bt.bench.veil_gold import Output, is_statement, item_is_right, score
from lingua_bt.language.parser import parse

TAKE = 'Subtree("take", "lamp")'


def test_told_facts_are_statements_and_actions_are_not() -> None:
    assert is_statement(parse("this is the kitchen").frame)
    assert is_statement(parse("the lamp is red").frame)
    assert not is_statement(parse("take the lamp").frame)
    assert not is_statement(parse("if the lamp is red take it").frame)
    assert not is_statement(None)


def test_a_gold_tree_is_matched_string_for_string() -> None:
    assert item_is_right(TAKE, Output(TAKE, False))
    assert not item_is_right(TAKE, Output('Subtree("take", "lamps")', False))
    assert not item_is_right(TAKE, Output(None, False))


def test_not_a_command_is_right_only_when_rejected_or_told() -> None:
    assert item_is_right(None, Output(None, False))
    assert item_is_right(None, Output('Tell(Assert("lamp", "red"))', True))
    assert not item_is_right(None, Output('Subtree("hello")', False))


def test_every_item_counts_and_the_split_adds_up() -> None:
    gold = [
        {"sample_id": 1, "sentence_id": 0, "sentence": "take the lamp", "tree": TAKE},
        {"sample_id": 1, "sentence_id": 1, "sentence": "take a lamp", "tree": TAKE},
        {"sample_id": 1, "sentence_id": 2, "sentence": "lamps", "tree": None},
        {"sample_id": 1, "sentence_id": 3, "sentence": "hello there", "tree": None},
        {"sample_id": 1, "sentence_id": 4, "sentence": "take it", "tree": TAKE},
    ]
    outputs = {
        (1, 0): Output(TAKE, False),
        (1, 1): Output('Subtree("take_a", "lamp")', False),
        (1, 2): Output(None, False),
        (1, 3): Output('Subtree("hello")', False),
        (1, 4): Output(None, False),
    }
    s = score(gold, outputs)
    assert (s.items, s.right) == (5, 2)
    assert (s.commands, s.commands_right, s.not_commands, s.not_commands_right) == (3, 1, 2, 1)
    assert (s.tree_right, s.tree_wrong, s.no_tree_right, s.no_tree_wrong) == (1, 2, 1, 1)
    assert [m["sentence_id"] for m in s.mismatches] == [1, 3, 4]
    assert s.pct == 40.0


def test_the_older_gold_spelling_of_a_double_object_is_the_current_one() -> None:
    # The gold sets annotated before issue 12 write the recipient first; the notation now writes
    # it as the prepositional argument ("to" or "for"): one convention, not a misreading.
    assert item_is_right(
        'Subtree("give", "me", "cup")', Output('Subtree("give_to", "cup", "me")', False)
    )
    assert item_is_right(
        'Subtree("get", "me", "towel")', Output('Subtree("get_for", "towel", "me")', False)
    )
    assert item_is_right(
        'Sequence(Subtree("go_to", "kitchen"), Subtree("bring", "me", "coke"))',
        Output('Sequence(Subtree("go_to", "kitchen"), Subtree("bring_to", "coke", "me"))', False),
    )


def test_one_spelling_still_tells_things_and_recipients_apart() -> None:
    gold = 'Subtree("give", "me", "cup")'
    assert not item_is_right(gold, Output('Subtree("give_to", "plate", "me")', False))
    assert not item_is_right(gold, Output('Subtree("give_to", "cup", "dog")', False))
    assert not item_is_right(gold, Output('Subtree("give", "cup")', False))
    assert not item_is_right(
        'Subtree("put_in", "cup", "box")', Output('Subtree("put_in", "box", "cup")', False)
    )
