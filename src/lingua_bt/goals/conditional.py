"""The words a conditional request's answer needs: what a tested condition says of the world.

"If the chairs are messy, tidy them": when the robot tests the condition in the world and it
does not hold, it says so in the person's words turned round ("The chairs aren't messy, so I
didn't tidy them."); a state no atom of the world can say ("unless it is sunny") is one it
cannot tell.
"""

from __future__ import annotations

from lingua_bt import frames as F


def is_test(frame: F.Frame) -> bool:
    """Whether a condition only says how the world is (no task of the robot's in it)."""
    return all(not isinstance(part, F.Task) for part in F.walk(frame))


def subject_words(subject: F.Frame) -> str:
    match subject:
        case F.Anaphora(word=word):
            return word  # "unless it is sunny": the person's "it", not what it was resolved to
        case F.ObjectFrame(text=text) if text:
            return text
        case F.ObjectFrame(noun=noun):
            return f"the {noun}"
        case F.Agent():
            return "I"
    return str(subject)


def cannot_tell(frame: F.Assertion) -> str:
    return f"I can't tell whether {subject_words(frame.subject)} is {_property(frame)}."


def how_it_is(condition: F.Frame, holds: bool) -> str | None:
    """The condition said as the world has it (``holds``: whether the words as said are true),
    or None when its shape has no short saying (a conjunction of states)."""
    match condition:
        case F.Not(child=child):
            return how_it_is(child, not holds)
        case F.Assertion(subject=subject, negated=negated):
            words = subject_words(subject)
            plural = isinstance(subject, F.ObjectFrame) and subject.cardinality.kind == "all"
            person = "I" if words == "I" else "they" if plural else "it"
            be = _BE[person][0 if holds != negated else 1]
            return f"{words[:1].upper()}{words[1:]} {be} {_property(condition)}"
    return None


def not_done(condition: F.Frame, then: F.Frame) -> str:
    """ "The chairs aren't messy, so I didn't tidy them." """
    tasks = [t.text for t in F.walk(then) if isinstance(t, F.Task) and t.text]
    did = f"so I didn't {' or '.join(tasks)}" if tasks else "so I did nothing"
    state = how_it_is(condition, False)
    return f"{state}, {did}." if state else f"That isn't so, {did}."


_BE = {"I": ("am", "am not"), "they": ("are", "aren't"), "it": ("is", "isn't")}


def _property(frame: F.Assertion) -> str:
    prop = frame.property
    if "adjective" in prop:
        return str(prop["adjective"])
    place = prop.get("object")
    place_words = subject_words(place) if isinstance(place, F.Frame) else str(place)
    return f"{prop.get('preposition', '')} {place_words}".strip()
