"""Every sentence the robot says, in one place.

Tree nodes, the dialogue and the interfaces never build user-facing sentences themselves: they call
these functions, so wording stays consistent and can be changed (or translated) here alone.
"""

from __future__ import annotations

from collections.abc import Sequence

from lingua_bt.language.inflect import plural


def _a(noun: str) -> str:
    return f"an {noun}" if noun[:1] in "aeiou" else f"a {noun}"


def _or_list(items: Sequence[str]) -> str:
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " or " + items[-1]


def _and_list(items: Sequence[str]) -> str:
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


NUMBER_WORDS = ["no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"]


def count(n: int, noun: str) -> str:
    word = NUMBER_WORDS[n] if n < len(NUMBER_WORDS) else str(n)
    return f"{word} {noun if n == 1 else plural(noun)}"


# --- grounding ------------------------------------------------------------------------------
def cannot_see(noun: str) -> str:
    return f"I can't see {_a(noun)}."


def dont_know_referent(word: str) -> str:
    return f"I don't know what '{word}' refers to."


def ambiguous(noun: str, options: Sequence[str], wanted: int = 1) -> str:
    """"I can see two balls: the red one or the green one?"."""
    lead = f"I can see {count(len(options), noun)}"
    if wanted == 1:
        return f"Which {noun}: {_or_list([f'the {o} one' for o in options])}?"
    return f"{lead}; which {wanted} do you mean: {_or_list([f'the {o} one' for o in options])}?"


def ambiguous_plain(noun: str, n: int, wanted: int = 1) -> str:
    return f"I can see {count(n, noun)} and can't tell them apart; I need {wanted}."


def too_few(noun: str, found: int, wanted: int) -> str:
    return f"I can only see {count(found, noun)}, not {wanted}."


# --- tasks ----------------------------------------------------------------------------------
def unknown_task(words: str) -> str:
    return f"I don't know how to {words}."


def how_do_i(words: str) -> str:
    return f"How do I {words}?"


def task_failed(words: str, why: str) -> str:
    return f"I couldn't {words}: {why}"


def done(words: str) -> str:
    return f"Done: {words}."


def condition_unmet(condition: str) -> str:
    return f"I can't {condition}."


def cannot_achieve(goal: str, why: str) -> str:
    return f"I can't find a way to {goal}: {why}"


def no_plan(goal: str) -> str:
    return f"I can't find a way to make {goal} true with what I know."


def primitive_failed(action: str, why: str) -> str:
    return f"{action} failed: {why}"


def not_understood(message: str) -> str:
    return message


def said(items: Sequence[str]) -> str:
    return _and_list(items)
