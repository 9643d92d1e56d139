"""Every sentence the robot says, in one place.

Tree nodes, the dialogue and the interfaces never build user-facing sentences themselves: they call
these functions, so wording stays consistent and can be changed (or translated) here alone.
"""

from __future__ import annotations

from collections.abc import Sequence

from lingua_bt.language.lexicon.inflect import past, plural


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
# Words that count or quantify but name no kind of thing: "an all" or "no anything" is no answer.
_NO_KIND = frozenset(
    {"all", "any", "anything", "nothing", "none", "something", "everything", "some", "each"}
)


def cannot_see(noun: str) -> str:
    if noun in _NO_KIND:
        return not_a_kind(noun)
    return f"I can't see {_a(noun)}."


def not_a_kind(word: str) -> str:
    """A quantifier read where a thing was expected ("all but one of ...")."""
    return f"I don't know which things '{word}' means there."


def not_there(described: str, instead: str = "", many: bool = False) -> str:
    """A thing said to be somewhere it is not ("the pot on the stove"), and what is used instead."""
    said = f"There {'are' if many else 'is'} no {described}"
    return f"{said}; I'll use {instead}." if instead else f"{said}."


def cannot_tell(noun: str, described: str, instead: str = "") -> str:
    """Words the robot cannot check ("the brown book", no colours known), and what it uses."""
    said = f"I can't tell which {noun} is the {described}"
    return f"{said}; I'll use {instead}." if instead else f"{said}."


def gone(thing: str) -> str:
    """A thing the robot was working with is no longer there."""
    return f"The {thing} has gone: I can't see it any more."


def dont_know_referent(word: str) -> str:
    return f"I don't know what '{word}' refers to."


def ambiguous(noun: str, options: Sequence[str], wanted: int = 1) -> str:
    """ "Which ball: the red one or the green one?"; options are phrases ("the red one", "the
    kitchen")."""
    if wanted == 1:
        return f"Which {noun}: {_or_list(list(options))}?"
    lead = f"I can see {count(len(options), noun)}"
    return f"{lead}; which {wanted} do you mean: {_or_list(list(options))}?"


def one(word: str) -> str:
    """An option named by a property: "the red one"."""
    return f"the {word} one"


def ambiguous_plain(noun: str, n: int, wanted: int = 1) -> str:
    return f"I can see {count(n, noun)} and can't tell them apart; I need {wanted}."


def none_left(noun: str, used: int) -> str:
    """A repeat has used every thing its indefinite description could mean."""
    if used == 1:
        return f"I've already used the only {noun}, and there is no other."
    if used == 2:
        return f"I've already used both {plural(noun)}, and there is no other."
    return f"I've already used all {count(used, noun)}, and there is no other."


def too_few(noun: str, found: int, wanted: int) -> str:
    return f"I can only see {count(found, noun)}, not {wanted}."


# --- tasks ----------------------------------------------------------------------------------
def unknown_task(words: str) -> str:
    return f"I don't know how to {words}."


def how_do_i(words: str) -> str:
    return f"How do I {words}?"


def task_failed(words: str, why: str) -> str:
    """ "I couldn't put the blue block in the box: I can't see a blue block." """
    if why[:2] not in ("I ", "I'") and why[:1].isupper():
        why = why[:1].lower() + why[1:]  # one sentence: the reason follows the colon
    return f"I couldn't {words}: {why}"


def partly_done(words: str, left: str, why: str) -> str:
    """ "I put two of the three blocks in the box, but not the red block: <why>" """
    if why[:2] not in ("I ", "I'") and why[:1].isupper():
        why = why[:1].lower() + why[1:]
    verb, _, rest = words.partition(" ")
    return f"I {past(verb)} {rest}, but not {left}: {why}"


def could_not_do() -> str:
    return "I couldn't do that."


_TIMES = {1: "once", 2: "twice"}


def done(facts: str, runs: int | None = None, already: bool = False) -> str:
    """ "Done: the red block is in the bin." / "Done (three times): ..."."""
    if runs is not None and runs > 1:
        return f"Done ({_TIMES.get(runs) or count(runs, 'time')}): {facts}."
    return f"Done: {facts}."


Fact = tuple[str, str, str]  # subject, verb, the rest: ("the bell", "has", "rung")


def done_plain() -> str:
    return "Done."


def nothing_needed() -> str:
    """A job that ended without doing anything ("if the table is empty ..." when it is not)."""
    return "Nothing needed doing."


def time_up(seconds: float) -> str:
    """ "for 30 seconds": the time given is over (whatever was under way was stopped)."""
    if seconds >= 60 and (seconds / 60).is_integer():
        n, unit = int(seconds / 60), "minute"
    elif float(seconds).is_integer():
        n, unit = int(seconds), "second"
    else:
        return f"Done: the {seconds:g} seconds are up."
    return f"Done: the {unit} is up." if n == 1 else f"Done: the {count(n, unit)} are up."


def fact(
    predicate: str,
    subjects: Sequence[tuple[str, int]],
    others: Sequence[str],
    negated: bool = False,
    already: bool = False,
) -> Fact:
    """A fact that now holds, its subjects grouped: "the red block is in the bin", "three red
    blocks are in the bin", "the bell has rung", "I am at the kitchen"."""
    many = len(subjects) > 1 or any(n > 1 for _, n in subjects)
    names = [("I" if s == "robot" else _the(s)) if n == 1 else count(n, s) for s, n in subjects]
    subject = _and_list(names)
    adverb = " already" if already else ""
    nt = " not" if negated else ""
    if predicate == "rung":
        return subject, f"{'have' if many else 'has'}{adverb}{nt}", "rung"
    if predicate in _ROBOT_FACTS:  # the café's RobotNear(X), Holding(X): said of the robot
        return "I", f"am{adverb}{nt}", f"{_ROBOT_FACTS[predicate]} {subject}"
    if predicate in _STATE_WORDS:  # the café's states: "the coffee is ready"
        be = "are" if many else _be(subject)
        words = " ".join([_STATE_WORDS[predicate], *(_the(o) for o in others)])
        return subject, f"{be}{adverb}{nt}", words
    be = "am" if subject == "I" else ("are" if many else _be(subject))
    words = " ".join([predicate.replace("_", " "), *(_the(o) for o in others)])
    return subject, f"{be}{adverb}{nt}", words


# The café spec's predicates: those said of the robot, and the words of the others' states.
_ROBOT_FACTS = {"RobotNear": "near", "Holding": "holding"}
_STATE_WORDS = {
    "On": "on",
    "Exists": "ready",
    "IsClean": "clean",
    "Active": "on",
    "Closed": "closed",
    "Low": "low",
}


def facts(parts: Sequence[Fact]) -> str:
    """Facts as one clause, those about the same subject joined: "the gripper is open and
    empty", "the red block is in the bin and the brakes are locked"."""
    merged: dict[tuple[str, str], list[str]] = {}
    for subject, verb, rest in parts:
        merged.setdefault((subject, verb), []).append(rest)
    return _and_list([f"{s} {v} {_and_list(rests)}" for (s, v), rests in merged.items()])


def gave_up(activity: str, ticks: int, still: str) -> str:
    """The tick budget of one instruction ran out: "I stopped ringing the bell after 2000 ticks:
    you asked me to keep going."."""
    return f"I stopped {activity} after {ticks} ticks: {still}."


def time_not_up() -> str:
    return "the time you gave me was not up yet"


def asked_to_repeat(times: int | None, runs: int) -> str:
    if times is None:
        return "you asked me to keep going until you tell me to stop"
    return f"I had done it {count(runs, 'time')} of {times}"


def still_waiting(condition: str, until: bool) -> str:
    if until:
        return f"I was still waiting until {condition}"
    return f"it was still the case that {condition}"


def still_working() -> str:
    return "it was taking longer than I may spend on one instruction"


def not_a_condition(words: str) -> str:
    return f"I understood that, but '{words}' is not something I can test."


def cannot_test(words: str) -> str:
    """A condition nothing in this world can make true: "(until) you finish the cake"."""
    return f"I have no way to tell when I {words}."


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


# --- planning (precondition repair) ---------------------------------------------------------
def _the(name: str) -> str:
    return name if name in ("me", "you", "I") else f"the {name}"


def _be(name: str) -> str:
    return "are" if name.endswith("s") and not name.endswith("ss") else "is"


def be(subject: str) -> str:
    """ "is" or "are" for a subject as said ("the brakes are", "it is", "I am")."""
    return {"I": "am", "you": "are", "they": "are", "we": "are"}.get(subject, _be(subject))


# What making an atom true (or false) is called: at(robot, bell) is "get to the bell".
_ACHIEVE = {
    ("at", False): "get to {1}",
    ("at", True): "leave {1}",
    ("locked", False): "lock {0}",
    ("locked", True): "unlock {0}",
    ("open", False): "open {0}",
    ("open", True): "close {0}",
    ("empty", False): "empty {0}",
    ("empty", True): "fill {0}",
    ("holding", False): "hold {1}",
    ("holding", True): "let go of {1}",
    ("rung", False): "ring {0}",
    ("in", False): "get {0} into {1}",
    ("on", False): "get {0} onto {1}",
    # the café's predicates (the spec's names)
    ("RobotNear", False): "go to {0}",
    ("RobotNear", True): "keep away from {0}",
    ("On", False): "get {0} onto {1}",
    ("On", True): "take {0} off {1}",
    ("Holding", False): "pick up {0}",
    ("Holding", True): "not hold {0}",
    ("Exists", False): "make {0}",
    ("IsClean", False): "clean {0}",
    ("Active", False): "turn {0} on",
    ("Active", True): "turn {0} off",
    ("Closed", False): "close {0}",
    ("Closed", True): "open {0}",
    ("Low", False): "turn {0} down",
    ("Low", True): "turn {0} up",
}


def achieve(predicate: str, names: Sequence[str], negated: bool = False) -> str:
    """The words for making an atom true: "get to the bell", "unlock the brakes"."""
    phrases = [_the(n) for n in names]
    template = _ACHIEVE.get((predicate, negated))
    if template is not None and len(phrases) >= template.count("{"):
        return template.format(*phrases)
    return f"make sure {state(predicate, names, negated)}"


def state(predicate: str, names: Sequence[str], negated: bool = False) -> str:
    """An atom as a statement: "the brakes are locked", "the bell is not reachable"."""
    if not names:
        return predicate.replace("_", " ")
    subject = "I" if names[0] == "robot" else _the(names[0])
    verb = "am" if subject == "I" else _be(names[0])
    words = predicate.replace("_", " ")
    rest = f" {_the(names[1])}" if len(names) > 1 else ""
    return f"{subject} {verb}{' not' if negated else ''} {words}{rest}"


def achieve_all(goals: Sequence[str]) -> str:
    return _and_list(goals)


def plan_found(goal: str, steps: Sequence[str]) -> str:
    """ "I need to get to the bell first: I'll unlock the brakes, then drive to the bell." """
    return f"I need to {goal} first: I'll {', then '.join(steps)}."


def will_achieve(goal: str, steps: Sequence[str]) -> str:
    """What the robot will do for a request: "To get the coffee onto table 2, I'll ..."."""
    return f"To {goal}, I'll {', then '.join(steps)}."


def cannot_watch(subject: str, happening: str, noticed: Sequence[str]) -> str:
    """A trigger on an event the world never reports: "I can't tell when a red block is
    showing up, so I won't wait for it; I do notice when a block appears on the table."."""
    said = f"I can't tell when {subject} is {happening}, so I won't wait for it"
    if not noticed:
        return f"{said}."
    return f"{said}; I do notice when {_or_list(list(noticed))}."


def moving_placed(thing: str, predicate: str, place: str) -> str:
    """A thing the robot put somewhere for an earlier instruction is moved again: "I'm taking
    the red block out of the box, where I had put it."."""
    away = {"in": "out of", "on": "off"}.get(predicate, "away from")
    return f"I'm taking {_the(thing)} {away} {_the(place)}, where I had put it."


def already_achieved(facts: str = "") -> str:
    """A request that asked for what already holds: "That's already the case: the tea is not on
    the table 1."."""
    return f"That's already the case: {facts}." if facts else "That's already the case."


def goal_out_of_reach(why: str) -> str:
    return f"I can't do that: {why}" if not why.startswith("I can't") else why


def noted_place(place: str) -> str:
    return f"Noted: you are at the {place}."


def offer_declined() -> str:
    return "All right, I'll leave it."


def welcome() -> str:
    return "You're welcome."


def greeting() -> str:
    return "Hello! What can I do for you?"


def no_such_thing(verb: str, noun: str) -> str:
    """ "I can't put that: there is no shelf here." """
    if noun in _NO_KIND:
        return f"I can't {verb} that: {not_a_kind(noun)}"
    return f"I can't {verb} that: there is no {noun} here."


def anything_else() -> str:
    """After saying why a request names nothing the robot can bring about."""
    return "Is there something else I can do for you?"


def say_again() -> str:
    """After words the robot could not read as a request."""
    return "Could you say it another way?"


def step_failed_in_plan(why: str) -> str:
    return why if why.endswith((".", "!", "?")) else why + "."


NEVER_CHANGES = ", and nothing I can do changes that."


def never_changes(state: str) -> str:
    """An unmet precondition no action changes: "the shed is not reachable"; said as the reason
    itself, with no "I can't find a way to ..." before it (``is_never_changes``)."""
    return state + NEVER_CHANGES


def is_never_changes(why: str) -> bool:
    return why.endswith(NEVER_CHANGES)


def nothing_achieves(goal: str) -> str:
    return f"I don't know anything that would {goal}."


def blocked_by(reasons: Sequence[str]) -> str:
    return f"{_and_list(reasons)}."


def no_plan_from_here(depth: int) -> str:
    return f"nothing I know how to do gets there from here (I looked {depth} steps ahead)."


def plan_gave_up(why: str, expanded: int) -> str:
    return f"I gave up looking for a plan ({why}, after {expanded} situations)."


def too_many_actions(limit: int) -> str:
    return (
        f"I gave up looking for a plan: with this many things there are more than {limit:,} "
        "actions I could take."
    )


def still_unmet(facts: str) -> str:
    """After a plan ran: "I did everything I planned, but the brakes are locked."."""
    return f"I did everything I planned, but {facts}."


def too_deep() -> str:
    return "fixing that needs more steps inside steps than I allow."


# --- dialogue: asking, learning, explaining, forgetting ----------------------------------------
def no_match(answer: str, noun: str) -> str:
    return f"None of them is {answer}."


def not_that_many(noun: str, there: int, said: int) -> str:
    return f"I can see {count(there, noun)}, not {NUMBER_WORDS[said] if said < 11 else said}."


def look_alike(noun: str, n: int) -> str:
    return f"I can see {count(n, noun)} that look the same to me; I'll take the first one."


def feeds_itself(trigger: str, times: int) -> str:
    """A trigger that sets itself off ("whenever you hear the bell, ring it")."""
    return (
        f"I stopped answering '{trigger}' after {times} times in a row: each time I did it, that "
        "set it off again, so it would never end. I'll answer it again when it happens without me."
    )


def unfinished_lesson(words: str, steps: list[str]) -> str:
    """The session ended in the middle of a lesson: nothing of it is saved, but its steps are said
    so that the person can teach them again."""
    if not steps:
        return f"I hadn't finished learning how to {words}, and you gave me no steps for it yet."
    given = ", then ".join(steps)
    return (
        f"I hadn't finished learning how to {words}, so it is not saved. "
        f"The steps you gave me were: {given}."
    )


def dropped(words: str) -> str:
    return f"OK, I won't {words}."


def step_needed() -> str:
    return "Tell me what to do as a step, or say 'try' when you are done."


def no_steps_yet(words: str) -> str:
    return f"You haven't told me how to {words} yet. What should I do first?"


def did_i_finish() -> str:
    return "Did I finish the task?"


def what_else() -> str:
    return "What else should I do?"


def yes_or_no(question: str) -> str:
    return f"Please say yes or no: {question}"


def try_failed(why: str, step: str = "") -> str:
    """A try failed (at a step): what the person can do about it."""
    if not step:
        return f"That didn't work: {why} Tell me more steps, or say 'try' again."
    return (
        f"That didn't work at '{step}': {why} Tell me a step to do before it, change it "
        "('no, ...'), drop it ('scratch that'), or say 'try' again."
    )


def replaced_step(old: str, new: str) -> str:
    return f"OK, not '{old}' but '{new}'."


def dropped_step(old: str) -> str:
    return f"OK, I've dropped '{old}'."


def start_again(words: str) -> str:
    return f"OK, let's start again. How do I {words}?"


def instead_of(activity: str) -> str:
    """ "actually, ..." outside a lesson, while another job is under way or asking."""
    return f"OK, I've stopped {activity}; I'll do that instead."


def redoing(words: str, times: int) -> str:
    """ "Again: ring the bell." / "Twice more: ..." (the person asked to repeat it)."""
    more = {1: "Again", 2: "Twice more"}.get(times, f"{times} more times")
    return f"{more}: {words}."


def nothing_to_redo() -> str:
    return "There is nothing to do again: you haven't asked me to do anything yet."


def no_step_to_redo(words: str) -> str:
    return f"There is no step to do again: you haven't told me any steps of how to {words} yet."


def redo_while_trying(words: str) -> str:
    return f"I'm trying how to {words} now; say it again when I ask you."


def nothing_to_correct() -> str:
    return "There's no step to change: I'm not learning anything right now."


def no_steps_to_correct(words: str) -> str:
    return f"You haven't told me any steps of how to {words} yet."


def step_before(new: str, failed: str) -> str:
    return f"OK, first '{new}', then '{failed}'."


def ask_when_there(words: str) -> str:
    """A step uses a task the robot does not know, which it will be taught when the try gets
    there (not now: the steps before it have not run yet)."""
    return f"I don't know how to {words} yet: I'll ask you when I get to that step."


def recursive_step(step: str, words: str) -> str:
    return (
        f"I can't make '{step}' a step of how to {words}: I'd have to {words} again inside "
        "itself and would never finish. To repeat steps, say 'repeatedly ...' or "
        "'... until ...'."
    )


def same_for_any(thing: str, kind: str) -> str:
    """A learned method that ignores one of its arguments (the steps name something else)."""
    return f"None of the steps depends on {thing}, so I'll do the same for any {kind}."


def learned(words: str) -> str:
    return f"OK, now I know how to {words}."


def nothing_pending() -> str:
    return "I'm not waiting for an answer."


def nothing_to_try() -> str:
    return "There's nothing for me to try: I'm not learning anything right now."


def stopped(n: int) -> str:
    return "Stopped." if n else "I'm not doing anything."


def not_doing(activity: str) -> str:
    """ "stop putting blocks in the bin" when nothing is doing that."""
    return f"I'm not {activity}."


def stopped_what(activities: Sequence[str]) -> str:
    """ "stop": what was cancelled ("Stopped putting the red block in the box and waiting until
    I see a blue block.")."""
    return f"Stopped {_and_list(activities)}." if activities else stopped(0)


def waiting_phrase(condition: str) -> str:
    return f"waiting until {condition}"


def doing(task: str, now: str | None = None) -> str:
    return f"I'm {task}; right now I'm {now}." if now and now != task else f"I'm {task}."


def doing_nothing() -> str:
    return "Nothing at the moment."


def waiting_for(condition: str) -> str:
    return f"I'm waiting until {condition}."


def learning_now(words: str) -> str:
    return f"I'm learning how to {words}."


def waiting_for_answer(question: str) -> str:
    return f"I'm waiting for your answer: {question}"


def explain_method(title: str, steps: str) -> str:
    return f"To {title}, {steps}."


def explain_primitive(words: str, doc: str) -> str:
    return f"That's one of my basic skills. {doc}" if doc else f"I just {words}; it's built in."


def unknown_word(word: str) -> str:
    return f"Sorry, I don't know the word '{word}'."


def where_is_there(words: str) -> str:
    """ "drive there" when no place was mentioned before."""
    return f"I don't know which place 'there' is in '{words}': please name the place."


def capabilities(known: Sequence[str], taught: Sequence[str]) -> str:
    """The answer to "help" / "what can you do?"."""
    mine = "; ".join(known) if known else "nothing yet"
    learnt = f" You taught me: {'; '.join(taught)}." if taught else ""
    return (
        f"I can {mine}.{learnt} Tell me what to do in plain English. If I don't know a verb, "
        "I'll ask you how: tell me the steps one by one, then say 'try'. You can ask me "
        "'how do you ...?', and say 'stop' to stop what I am doing."
    )


def cannot_answer() -> str:
    return "I can't answer that kind of question yet."


def yes() -> str:
    return "Yes."


def no() -> str:
    return "No."


def confirm_forget(words: str) -> str:
    return f"Do you want me to forget how to {words}?"


def confirm_forget_used(words: str, users: Sequence[str]) -> str:
    """Forgetting a method other methods use: name them, and ask."""
    return (
        f"I use it to {_and_list(list(users))}, which would stop working. "
        f"Do you want me to forget how to {words} anyway?"
    )


def confirm_forget_place(name: str) -> str:
    return f"Do you want me to forget where the {name} is?"


def kept_place(name: str) -> str:
    return f"OK, I still know where the {name} is."


def forgot_place(name: str) -> str:
    return f"OK, I've forgotten where the {name} is."


def nothing_taught() -> str:
    return "You haven't taught me anything I could forget yet."


def no_rule() -> str:
    return "You haven't given me any rule to forget."


def no_such_rule(words: str) -> str:
    return f"You didn't tell me not to {words}."


def permitted(words: str) -> str:
    return f"OK, I may {words} again."


def rule_lifted(words: str) -> str:
    return f"OK, I've forgotten that I mustn't {words}." if words else "OK."


def forgot(words: str) -> str:
    return f"OK, I've forgotten how to {words}."


def kept(words: str) -> str:
    return f"OK, I still know how to {words}."


def cannot_forget_builtin(words: str) -> str:
    return f"I can't forget how to {words}: it is one of my basic skills."


def world_not_saved(why: str) -> str:
    """What the person taught about the world could not be written (it is still known now)."""
    return f"{why} I still know what you told me about this world, until I stop."


def named_place(name: str) -> str:
    return f"OK, this is the {name}."


def move_place(name: str) -> str:
    return f"I know the {name} already, somewhere else. Shall I move it here?"


def rename_place(old: str, new: str) -> str:
    return f"This is the {old}. Shall I call it the {new} instead?"


def place_moved(name: str) -> str:
    return f"OK, the {name} is here now."


def place_kept(name: str) -> str:
    return f"OK, the {name} stays as it was."


def told_not_to(words: str) -> str:
    """Refusing a task that breaks a "do not ..." the person said: "touch the red block"."""
    return f"You told me not to {words}."


# --- faults: the robot says what went wrong inside it, and goes on ---------------------------
def job_crashed(error: str) -> str:
    return f"Something went wrong inside me ({error}), so I stopped doing that. I carry on."


def turn_crashed(text: str, error: str) -> str:
    return (
        f"Something went wrong inside me while I was working out '{text}' ({error}). "
        "I carry on; please say it another way."
    )


def not_saved(words: str, reason: str) -> str:
    return (
        f"I know how to {words} now, but I couldn't save it: {reason} I'll keep it in memory and "
        "try again after the next lesson; type @save to retry now, or @save DIR to write what I "
        "know to another directory (lingua methods import DIR reads it back)."
    )


def saved(n: int, directory: str) -> str:
    return f"(saved {n} method file(s) to {directory})"


def still_unsaved(n: int, reason: str) -> str:
    return f"I still couldn't save {n} lesson(s): {reason} They are safe in memory for now."


def store_not_updated(reason: str) -> str:
    return f"I couldn't update my methods on disk: {reason} I keep the change in memory for now."


def recursive_lesson(words: str, cycle: str) -> str:
    return (
        f"I can't learn to {words} that way: {cycle}, so it would never finish. "
        "Tell me steps that end."
    )


def calls_too_deep(words: str, depth: int) -> str:
    return (
        f"I stopped trying to {words}: it calls other tasks more than {depth} deep, "
        "so it would never finish."
    )
