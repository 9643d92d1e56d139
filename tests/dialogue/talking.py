"""Helpers of the dialogue tests (a module with a unique name, so test folders never clash)."""

from __future__ import annotations

from lingua_bt.dialogue.session import Session


def talk(session: Session, *utterances: str, max_ticks: int = 5000) -> list[str]:
    """Say each utterance, run until idle, and return what the robot said meanwhile."""
    start = len(session.transcript)
    for text in utterances:
        if text.startswith("@"):
            session.domain.directive(text)
        else:
            session.hear(text)
        session.run_until_idle(max_ticks)
    return session.said_since(start)


def questions(lines: list[str]) -> list[str]:
    return [line for line in lines if line.endswith("?")]
