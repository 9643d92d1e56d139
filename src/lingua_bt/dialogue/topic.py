"""The topic of the dialogue: what "it" means in the next utterance."""

from __future__ import annotations

from lingua_bt import frames as f


def topic_of(frame: f.Frame) -> f.Frame | None:
    """The object an utterance was about: the first argument of its last task."""
    last: f.Frame | None = None
    for node in f.walk(frame):
        if isinstance(node, f.Task) and node.args:
            first = node.args[0]
            if isinstance(first, f.Anaphora):
                first = first.resolved  # type: ignore[assignment]
            if isinstance(first, (f.ObjectFrame, f.Ref, f.SetFrame)):
                last = first
    return last
