"""``lingua chat`` as a person uses it: a real process reading typed lines."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

TYPED = """\
@spawn block color=red on=table
@spawn block color=blue on=table
pick up the block
the red one
@fly
please frobnicate
"""


def chat(methods: Path, *flags: str, typed: str = TYPED) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "lingua_bt.interfaces.cli",
            "chat",
            "--methods",
            str(methods),
            *flags,
        ],
        input=typed,
        capture_output=True,
        text=True,
        timeout=120,
        env={"COLUMNS": "200", "PATH": "/usr/bin:/bin"},
    )


def test_chat_asks_answers_and_explains_bad_input(methods_dir: Path) -> None:
    done = chat(methods_dir)
    out = done.stdout
    assert done.returncode == 0, done.stderr
    assert "(a red block appears on the table)" in out
    assert "R: Which block: the red one or the blue one?" in out
    assert "Unknown directive @fly" in out
    assert "R: Sorry, I don't know the word 'frobnicate'." in out
    assert "Traceback" not in out + done.stderr


def test_chat_shows_the_tree_after_each_turn(methods_dir: Path) -> None:
    out = chat(methods_dir, "--show-tree").stdout
    assert "--> Lingua" in out and 'Subtree("pick_up", "block")' in out


def test_chat_ending_in_a_lesson_says_what_is_not_saved(methods_dir: Path) -> None:
    typed = "@spawn block color=red on=table\nstow the block\nput it in the bin\n"
    out = " ".join(chat(methods_dir, typed=typed).stdout.split())  # it ends inside the lesson
    assert (
        "I hadn't finished learning how to stow the block, so it is not saved. "
        "The steps you gave me were: put it in the bin." in out
    )


def test_help_and_quit_are_the_chats_words_not_verbs_or_steps(methods_dir: Path) -> None:
    typed = "help\n@spawn block color=red on=table\nstow the block\nput it in the bin\nQuit.\n"
    typed += "put the red block in the box\n"  # after 'quit' nothing more is read
    done = chat(methods_dir, typed=typed)
    out = " ".join(done.stdout.split())
    assert done.returncode == 0, done.stderr
    assert "R: I can " in out and "put a block in a container" in out
    assert "How do I help?" not in out and "How do I quit?" not in out
    assert "The steps you gave me were: put it in the bin." in out  # 'quit' is no step
    assert "R: Done" not in out
