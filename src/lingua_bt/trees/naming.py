"""The words frames are said in by the person, and the notation of the things in tree nodes.

``frames.words`` walks the frames; this module holds the person's vocabulary (``PERSON``: lesson
steps quoted back, "move to the bin", "if it is red put it in the bin"; the robot's words are
these but where it says otherwise, ``dialogue.explain``) and the notation's (``NOTATION``: a thing
by its noun, a dialogue frame as ``Question("how", ...)``; ``pipeline`` adds programs' trees).
"""

from __future__ import annotations

from lingua_bt.frames import Task
from lingua_bt.frames.words import Words
from lingua_bt.language.lexicon.inflect import gerund

PERSON = Words(
    steps={
        "task": "{task}",
        "negated_task": "do not {task}",
        "statement": ("{text}", "{told}"),
        "and": " and ",
        "not_task": "do not {step}",
        "not": "do not {step}",
        "while": "{body} while {condition}",
        "assertion": "{condition}",
        "or": " or ",
        "if": ("if {condition} {then}, otherwise {else_}", "if {condition} {then}"),
        "when": "when {condition} {body}",
        "whenever": "whenever {condition} {body}",
        "until": "{body} until {condition}",
        "repeat": ("{body} {times} times", "{body} repeatedly"),
        "for_duration": "{body} for {seconds:g} seconds",
    },
    conditions={"not": "not {condition}", "task": "you {task}", "and": " and ", "or": " or "},
    things={
        "object": ("{text}", "the {noun}"),
        "anaphora": ("{word}", "it"),
        "agent": "yourself",
        "speaker": "me",
        "param": ("the {noun}", "it"),
        "ref": ("the {noun}", "it"),
    },
    task=("{said}", "{words}"),  # a task said as a gerund ("keep ringing the bell") as a command
    gerund=gerund,
)

NOTATION = Words(
    steps={
        "affirmative": "Affirmative()",
        "negative": "Negative()",
        "terminal": "Terminal()",
        "cancel": ("Cancel({task})", "Cancel()"),  # "stop patrolling": what to stop
        "redo": 'Redo("{times}")',
        "question": ('Question("{kind}", {task})', 'Question("{kind}")'),
        "forget": ('Forget("{what}", {task})', 'Forget("{what}")'),
        "correction": ('Correction("{kind}", {step})', 'Correction("{kind}")'),
        "permit": "Permit({task})",
        "not_task": "Not({step})",
        "not": "Not({step})",
        "thing": 'Object("{thing}")',
    },
    conditions={},
    things={
        "object": "{noun}",
        "anaphora": ("{resolved}", "{word}", "it"),  # a pronoun by its antecedent
        "agent": "you",
        "speaker": "me",
        "param": ("{noun}", "{name}"),
        "ref": ("{noun}", "{ids}"),
    },
    other='{kind}("{text}")',
)

arg_text = NOTATION.thing  # an argument in the compact notation: "block", "you", "me"
phrase = PERSON.thing  # an argument as a person would say it: "the red block", "it"
task_words = PERSON.verb  # a task's words, for questions: "put the block away"
step_words = PERSON.step  # a lesson step as the person would give it, for quoting it back
condition_words = PERSON.condition  # "it is red", "you see a block", "the gripper is not open"


def subtree_notation(task: Task) -> str:
    return f'Subtree("{task.name}"' + "".join(f', "{arg_text(a)}"' for a in task.args) + ")"
