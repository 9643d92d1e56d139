"""The topic of the dialogue: what "it" means in the next utterance."""

from __future__ import annotations

from lingua_bt import frames as f


def topic_of(frame: f.Frame) -> f.Frame | None:
    """The object an utterance was about: the first argument of its last task."""
    last: f.Frame | None = None
    for node in f.walk(frame):
        match node:
            case f.Task(
                args=(f.Anaphora(resolved=f.ObjectFrame() | f.Ref() | f.SetFrame() as it), *_)
            ):
                last = it
            case f.Task(args=(f.ObjectFrame() | f.Ref() | f.SetFrame() as it, *_)):
                last = it
    return last
