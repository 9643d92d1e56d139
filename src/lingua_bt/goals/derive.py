"""From the frames of a request to the goal it asks for, through the methods' effects.

A task frame is matched to a method of the registry (by the domain's words for its methods, see
``Vocabulary.methods``, else by its label), its arguments are grounded in the world against the
method's typed parameters, and the goal of the task is the method's effects with the parameters
bound (an effect over every object, ``not RobotNear(*)``, says what else changes and is no goal).
A condition the person states (an assertion: "the curtain is closed", "the coffee is on table 2")
becomes the atom the domain's words for states and places name. The rest is structure:

===========================  ==========================================================
frame                        goal
===========================  ==========================================================
sequence A, B                A & B, where what B makes true replaces what it undoes of A
                             ("get the cake and put it on table 2": On_Cake_Table2 only)
selector, "or" set           A | B (the robot achieves one branch)
if C A (else B)              C & A  (| ~C & B): the condition is part of what is wanted,
                             as the café spec's demonstrations have it ("unless C": ~C);
                             tested in the world instead (``in_world``, the robot that
                             acts): A if C holds now, else B, else nothing and it says why
when / while / until C A     C & A (a condition that is a task of the robot, "while you
                             bring the cake", is that task's goal)
not A, "do not", "avoid"     ~A
"the lights" (all), "a light" every one of them (&), any one (|)
told "I am at table 3"       where the speaker is: "bring me X" then means X to table 3
told "it is gloomy here"     an offer the domain makes ("Shall I turn on a light?")
===========================  ==========================================================

Everything here is pure: the knowledge base is only read. Problems are ``GoalError`` values with
a sentence for the person (nothing known by that name, which one, no method for it).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from itertools import permutations
from typing import Protocol

from lingua_bt import frames as F
from lingua_bt import messages
from lingua_bt.errors import LinguaError
from lingua_bt.goals.conditional import cannot_tell, is_test, not_done
from lingua_bt.goals.formula import (
    And,
    Atom,
    Formula,
    Not,
    Or,
    conj,
    disj,
    evaluate,
    literal,
    negate,
)
from lingua_bt.memory.method import Condition, Method, Parameter
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.world.grounding import PREPOSITIONS, Grounding, ground
from lingua_bt.world.kb import KnowledgeBase

Accepts = Callable[[str], bool]


class GoalError(LinguaError):
    kind = "NoGoal"


class AmbiguousGoal(GoalError):
    """ "Which table do you mean?": the things the description could name (the answer picks)."""

    kind = "Ambiguous"

    def __init__(self, message: str, candidates: tuple[str, ...] = ()) -> None:
        super().__init__(message)
        self.candidates = candidates


class UnknownState(GoalError):
    """A state word no atom of the world says of a thing ("the curtain is sunny")."""

    def __init__(self, message: str, assertion: F.Assertion | None = None) -> None:
        super().__init__(message)
        self.assertion = assertion


class UnknownRequest(GoalError):
    """No method of the robot's is named by the request's verb (a lesson could teach one)."""

    kind = "UnknownTask"


@dataclass(frozen=True)
class Offer:
    """What the robot proposes about a state it was told of: the question it asks, and the
    request it takes on if the answer is yes, in words it understands ("turn on a light")."""

    question: str
    words: str


class Vocabulary(Protocol):
    """What a domain that takes requests tells the derivation (the café implements it)."""

    def idle(self, task: F.Task) -> bool:
        """Whether a task asks for nothing to change ("wait there", after going there)."""
        ...

    def methods(self, task: F.Task) -> list[tuple[str, bool]]:
        """The method labels a task's verb may mean, in order, each with whether the verb asks
        for the opposite of the method's goal ("avoid the bar": ``("drive_to", True)``)."""
        ...

    def ground(self, frame: F.Frame, kb: KnowledgeBase, accepts: Accepts) -> Grounding:
        """The things a description names, among those ``accepts`` lets through."""
        ...

    def state(self, subject: str, word: str, kb: KnowledgeBase) -> Condition | None:
        """The atom "<subject> is <word>" states ("Curtain", "closed": ``Closed(Curtain)``)."""
        ...

    def placement(
        self, subject: str, preposition: str, place: str, kb: KnowledgeBase
    ) -> Condition | None:
        """The atom "<subject> is <preposition> <place>" states (``On(Coffee, Table2)``)."""
        ...

    def supersedes(self, later: Condition, earlier: Condition) -> bool:
        """Whether making ``later`` true undoes ``earlier`` (an item is in one place at a time)."""
        ...

    def offer(self, told: F.Frame, kb: KnowledgeBase) -> Offer | str | None:
        """What to offer when told a state ("it's gloomy"): an offer, or a sentence to say."""
        ...

    def name(self, thing: str, kb: KnowledgeBase) -> str:
        """How the robot says a thing."""
        ...

    def act(self, noun: str) -> str | None:
        """The verb a noun of doing stands for ("a wipe": wipe) when the noun is no thing and
        the verb is one of the domain's, else None."""
        ...


@dataclass
class GoalContext:
    """What a conversation has established that later requests rely on."""

    speaker_place: str | None = None


@dataclass(frozen=True)
class Request:
    """What a request asks for: a goal (None if none), and offers made about told states."""

    goal: Formula | None
    offers: tuple[Offer, ...] = ()
    said: tuple[str, ...] = ()  # what the robot answers to told states it can do nothing about


@dataclass
class Deriver:
    """Derives goals against one registry, world and vocabulary (see the module docstring)."""

    methods: MethodRegistry
    kb: KnowledgeBase
    vocabulary: Vocabulary | None = None
    context: GoalContext = field(default_factory=GoalContext)
    # a condition of the world ("if the chairs are messy") is tested in it now, not made a goal
    in_world: bool = False
    # the answer to "Which table do you mean?": a description naming several of these, one
    chosen: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        # predicates some method changes; a precondition on any other is static
        self._fluent = {c.predicate for m in self.methods for c in m.effects}
        self._places_told: set[F.Frame] = set()

    # --- entry point ------------------------------------------------------------------------
    def request(self, frame: F.Frame) -> Request:
        offers: list[Offer] = []
        said: list[str] = []
        for told in _told_places(frame):  # "Bring me X? I'm in the nook.": the whole turn
            self.told(told, offers, said)
        goal = self.goal(frame, offers, said)
        return Request(goal, tuple(offers), tuple(said))

    def goal(self, frame: F.Frame, offers: list[Offer], said: list[str]) -> Formula | None:
        match frame:
            case F.Sequence(children=children):
                return self._sequence(self._steps(children, offers, said))
            case F.Selector(children=children):
                return disj(g for c in children if (g := self.goal(c, offers, said)) is not None)
            case F.If(condition=c, then=then, else_=else_):
                main = self.goal(then, offers, said)  # what cannot be done is said first
                test = self._test(c)
                if self.in_world and test is not None and is_test(c):
                    return self._tested(test, frame, offers, said, main)
                yes = self._sequence([test, main])
                if else_ is None:
                    return yes
                no = self._sequence([_not(test), self.goal(else_, offers, said)])
                return disj(g for g in (yes, no) if g is not None)
            case (
                F.When(condition=c, body=body)
                | F.While(condition=c, body=body)
                | F.Until(condition=c, body=body)
            ):
                return self._sequence([self.condition(c), self.goal(body, offers, said)])
            case F.Repeat(body=body) | F.ForDuration(body=body):
                return self.goal(body, offers, said)
            # "don't go near the exit while you serve": the condition stays a condition, only
            # what is done under it is negated
            case F.Not(child=F.If() as scoped):
                return self.goal(replace(scoped, then=F.Not(scoped.then)), offers, said)
            case F.Not(child=F.While() | F.When() | F.Until() as scoped):
                return self.goal(replace(scoped, body=F.Not(scoped.body)), offers, said)
            case F.Not(child=child):
                inner = self.goal(child, offers, said)
                return negate(inner) if inner is not None else None
            case F.Task():
                return self.task(frame)
            case F.Assertion(told=True) | F.Statement():
                self.told(frame, offers, said)
                return None
            case F.Assertion():
                return self.condition(frame)
        return None

    def _steps(
        self, children: Sequence[F.Frame], offers: list[Offer], said: list[str]
    ) -> list[Formula | None]:
        """The goals of a sequence's parts. A check right after a task that names no state of
        this world is the purpose the task is done for ("close the curtains so that it is not
        so bright"): the task says what is wanted, the purpose why; it is left out."""
        out: list[Formula | None] = []
        for k, child in enumerate(children):
            purpose = k > 0 and isinstance(children[k - 1], F.Task) and _check(child)
            try:
                out.append(self.goal(child, offers, said))
            except GoalError:
                if not purpose:
                    raise
        return out

    # --- tasks ----------------------------------------------------------------------------------
    def task(self, task: F.Task) -> Formula | None:
        if self.vocabulary is not None and self.vocabulary.idle(task):
            return None
        args = list(task.args)  # pronouns kept: one supplied by ellipsis may be dropped
        for index, arg in enumerate(map(_unwrap, args)):
            if isinstance(arg, F.SetFrame):  # "bring the cake and the pie": one goal per item
                each = [self._each(task, args, index, arg, i) for i in arg.items]
                parts = [p for p in each if p is not None]
                return (disj(parts) if arg.connective == "or" else conj(parts)) or _never()
        task = _with_source(task)  # "clear the chips off table 1": the place an argument
        args = list(task.args)
        candidates = self.vocabulary.methods(task) if self.vocabulary else []
        if not candidates:
            label = self.methods.resolve(task.name, len(args))
            candidates = [(label, False)] if label else []
        if not candidates:
            raise UnknownRequest(f"I don't know how to {_words(task)}.")
        problems: list[GoalError] = []
        source = source_preposition(task) is not None
        for label, opposite in candidates:
            # "take the chips off table 1": the place is where the thing leaves, never where it
            # goes; a verb with no opposite for it ("get the tray from bar 2") just fetches
            called = args[:-1] if source and not opposite else args
            for method in self.methods.overloads(label):
                try:
                    goal = self._call(method, called)
                except GoalError as why:
                    problems.append(why)
                    continue
                if goal is not None:
                    flipped = opposite != task.negated
                    return negate(goal) if flipped else goal
        if problems:
            raise _best(problems)
        unknown = self._unknown_things(args)
        done = self._act(task, args, unknown)
        if done is not None:
            return done
        if unknown:
            raise GoalError(messages.no_such_thing(task.verb, unknown[0]))
        raise GoalError(f"I can't {task.verb} that.")

    def _act(self, task: F.Task, args: list[F.Frame], unknown: list[str]) -> Formula | None:
        """ "The table could do with a wipe" ("bring a wipe to the table"), "give the floor a
        sweep": a thing asked for that is a noun of doing is that doing, to the rest."""
        if self.vocabulary is None or len(args) < 2:
            return None
        for arg in map(_unwrap, args):
            if not isinstance(arg, F.ObjectFrame) or arg.noun not in unknown:
                continue
            verb = self.vocabulary.act(arg.noun)
            if verb is not None:
                rest = tuple(a for a in args if _unwrap(a) is not arg)
                return self.task(F.Task(verb, verb, None, rest, task.negated, task.text))
        return None

    def _each(
        self, task: F.Task, args: list[F.Frame], index: int, choice: F.SetFrame, item: F.Frame
    ) -> Formula | None:
        """The goal of a task for one item of a set among its arguments. An alternative that
        cannot stand where the set does is another thing for the place its first item names:
        "take some bread to the lounge, or a sandwich" (the grammar reads "the lounge or a
        sandwich" as the places)."""
        if choice.connective == "or" and index > 0 and item is not choice.items[0]:
            kinds = self._kinds(item)
            # the argument it stands for: the nearest before of its kind ("a soft drink for
            # table 2, or else a bottled drink": "me" of the wish between them)
            like = next((k for k in range(index - 1, -1, -1) if kinds & self._kinds(args[k])), None)
            if like is not None and not kinds & self._kinds(choice.items[0]):
                first = _with(args, index, choice.items[0])
                return self.task(replace(task, args=_with(list(first), like, item)))
        return self.task(replace(task, args=_with(args, index, item)))

    def _kinds(self, frame: F.Frame) -> set[str]:
        """The kinds (types just below ``thing``: item, place...) of what a phrase names."""
        frame = _unwrap(frame)
        if not isinstance(frame, F.ObjectFrame):
            return set()
        found = self._ground(frame, lambda thing: thing in self.kb).candidates
        lines = [self.kb.types.ancestors(self.kb[c].type) for c in found]
        return {line[-2] if len(line) > 1 else line[-1] for line in lines}

    def _unknown_things(self, args: Sequence[F.Frame]) -> list[str]:
        """The nouns of the arguments that name nothing in this world at all ("the shelf", "a
        croissant" where there is none): why no method could take them."""
        return [
            arg.noun
            for arg in map(_unwrap, args)
            if isinstance(arg, F.ObjectFrame)
            and arg.noun
            and not self._ground(arg, lambda thing: thing in self.kb).candidates
        ]

    def _call(self, method: Method, args: list[F.Frame]) -> Formula | None:
        """The goal of calling a method with these arguments, or None when they do not fit it.

        Besides the arguments as given: where the speaker sits for "me" ("bring me X" after "I'm
        at table 3"), the place a phrase on the last object names for a missing destination
        ("provide some chips at the third table", the phrase read as describing the chips), and
        without the objects the parser only guessed by ellipsis ("wipe down table 1" after "the
        chairs", read as "wipe it down table 1")."""
        speaker = any(isinstance(_unwrap(a), F.Speaker) for a in args)
        things = [a for a in args if not isinstance(_unwrap(a), (F.Speaker, F.Agent))]
        guessed = [a for a in things if not (isinstance(a, F.Anaphora) and a.word == "")]
        place = self.context.speaker_place if speaker else None
        want = len(method.params)
        fits: list[list[F.Frame | str]] = []
        for given in (things, guessed) if guessed != things else (things,):
            if want == len(given):
                fits.append(list(given))
            if place is not None and want == len(given) + 1:
                fits.insert(0, [*given, place])  # "bring me X" where the speaker sits: X there
            if want == len(given) + 1 and given:
                fits.extend([*given[:-1], *split] for split in _placed(given[-1]))
        problems: list[GoalError] = []
        for fit in fits:
            for order in _orders(fit):
                try:
                    binding = self._bind(method, order)
                except GoalError as why:
                    problems.append(why)
                    continue
                if binding is not None:
                    return self._effects(method, binding)
        if problems:
            raise _best(problems)
        return None

    def _bind(self, method: Method, args: Sequence[F.Frame | str]) -> _Bindings | None:
        """Each way of grounding the arguments against the method's parameters (several when a
        description names several things), or None when an argument fits no parameter."""
        options: list[tuple[Parameter, Grounding]] = []
        for param, arg in zip(method.params, args, strict=True):
            accepts = self._accepts(method, param)
            if isinstance(arg, str):
                if not accepts(arg):
                    return None
                options.append((param, Grounding(arg, (arg,), 1)))
                continue
            found = self._ground(arg, accepts)
            for place in _placed_objects(arg) if not found.candidates else ():
                # "for the customer at table 3", "to the guests in the lounge": where they are
                found = self._ground(place, accepts)
                if found.candidates:
                    break
            if not found.candidates:
                return None
            options.append((param, found))
        return _Bindings(options, self)

    def _effects(self, method: Method, bindings: _Bindings) -> Formula:
        """The goal of the method under each binding: its effects (wildcards left out), joined
        as the descriptions ask (every one of "the lights", any one of "a light")."""
        return bindings.formula(
            lambda b: conj(literal(c.bind(b)) for c in method.effects if not c.wildcard) or _never()
        )

    def _accepts(self, method: Method, param: Parameter) -> Accepts:
        """Things of the parameter's type that pass the method's static preconditions on it."""
        static = [
            c
            for c in method.preconditions
            if c.predicate not in self._fluent and c.terms == (f"?{param.name}",)
        ]
        kb = self.kb

        def accepts(thing: str) -> bool:
            if thing not in kb or not kb.types.is_a(kb[thing].type, param.type):
                return False
            return all(kb.holds(c.predicate, thing) != c.negated for c in static)

        return accepts

    def pick(self, answer: F.Frame, among: Sequence[str]) -> tuple[str, ...]:
        """The things of ``among`` an answer to "which one?" names ("table 2")."""
        return self._found(answer, lambda thing: thing in among).candidates

    def _ground(self, frame: F.Frame, accepts: Accepts) -> Grounding:
        found = self._found(frame, accepts)
        if found.wanted == 1 and not found.indefinite:
            picked = tuple(c for c in found.candidates if c in self.chosen)
            if len(picked) == 1:
                return replace(found, candidates=picked)
        return found

    def _found(self, frame: F.Frame, accepts: Accepts) -> Grounding:
        if isinstance(frame, F.Anaphora) and frame.resolved is None:
            raise GoalError(f"I don't know what '{frame.word or 'it'}' refers to.")
        frame = _unwrap(frame)
        if self.vocabulary is not None:
            return self.vocabulary.ground(frame, self.kb, accepts)
        found = ground(frame, self.kb)
        return Grounding(
            found.noun,
            tuple(c for c in found.candidates if accepts(c)),
            found.wanted,
            found.indefinite,
        )

    # --- conditions and statements -------------------------------------------------------------
    def condition(self, frame: F.Frame) -> Formula | None:
        """The goal a stated condition names (None when it names none, e.g. "if you see X")."""
        match frame:
            case F.Not(child=child):
                return _not(self.condition(child))
            case F.Sequence(children=children):
                return conj(g for c in children if (g := self.condition(c)) is not None)
            case F.Selector(children=children):
                return disj(g for c in children if (g := self.condition(c)) is not None)
            case F.Assertion():
                return self.assertion(frame)
            case F.Task(verb=verb) if verb not in _SENSING:
                try:
                    return self.task(frame)  # "once you have made the coffee", "while you bring"
                except GoalError:
                    return None
        return None

    def _test(self, frame: F.Frame) -> Formula | None:
        """A condition's formula; a state word the world has no atom for is one the robot
        cannot tell, never one it would make true."""
        try:
            return self.condition(frame)
        except UnknownState as why:
            if why.assertion is None:
                raise
            raise GoalError(cannot_tell(why.assertion)) from None

    def tested(self, frame: F.Frame) -> list[Formula]:
        """The conditions of the world a request's conditionals test (``in_world``)."""
        out = []
        for part in F.walk(frame):
            if isinstance(part, F.If) and is_test(part.condition):
                try:
                    test = self._test(part.condition)
                except GoalError:
                    continue
                if test is not None:
                    out.append(test)
        return out

    def _tested(
        self,
        test: Formula,
        frame: F.If,
        offers: list[Offer],
        said: list[str],
        main: Formula | None,
    ) -> Formula | None:
        """The goal of a conditional whose condition is tested in the world now."""

        def holds(c: Condition) -> bool:
            return self.kb.holds(c.predicate, *c.terms[:2]) != c.negated

        if evaluate(test, holds):
            return main
        if frame.else_ is not None:
            return self.goal(frame.else_, offers, said)
        said.append(not_done(frame.condition, frame.then))
        return None

    def assertion(self, frame: F.Assertion) -> Formula:
        subject = _unwrap(frame.subject)
        prop = frame.property
        ambient = self._ambient(subject, prop)
        if ambient is not None:
            return negate(literal(ambient)) if frame.negated else literal(ambient)
        if isinstance(subject, F.Anaphora) and subject.resolved is None and "adjective" in prop:
            # "if it is raining": an "it" of no thing, and no state of the world its word says
            raise UnknownState(f"I don't know what '{subject.word or 'it'}' refers to.", frame)
        some = False  # an indefinite subject ("a" one): any one of the things it names will do
        if isinstance(subject, F.Agent):
            ids: tuple[str, ...] = tuple(t.id for t in self.kb.things("robot"))
        else:
            found = self._ground(subject, lambda _: True)
            if not found.candidates:
                raise GoalError(f"I don't know anything called '{_noun(subject)}' here.")
            ids = found.candidates
            some = found.indefinite and found.wanted == 1
        parts = []
        for thing in ids:
            if "adjective" in prop:
                try:
                    atom = self._state(thing, str(prop["adjective"]))
                except UnknownState as why:
                    raise UnknownState(why.message, frame) from None
            else:
                atom = self._placement(thing, str(prop["preposition"]), prop["object"])
            parts.append(literal(atom))
        formula = (disj(parts) if some else conj(parts)) or _never()
        return negate(formula) if frame.negated else formula

    def _ambient(self, subject: F.Frame, prop: dict[str, object]) -> Condition | None:
        """ "Make it warmer": an "it" that stands for nothing said is the weather's, the one
        state of the world the word can say ("warmer": the temperature is not low)."""
        if not isinstance(subject, F.Anaphora) or subject.resolved is not None:
            return None
        if self.vocabulary is None or "adjective" not in prop:
            return None
        word = str(prop["adjective"])
        atoms = {
            atom
            for t in self.kb.things()
            if (atom := self.vocabulary.state(t.id, word, self.kb)) is not None
        }
        return atoms.pop() if len(atoms) == 1 else None

    def _state(self, thing: str, word: str) -> Condition:
        atom = self.vocabulary.state(thing, word, self.kb) if self.vocabulary else None
        if atom is None and self.vocabulary and " " in word:  # "ready for service"
            atom = self.vocabulary.state(thing, word.split()[0], self.kb)
        if atom is None and self.vocabulary is None:
            atom = Condition(word, (thing,))
        if atom is None:
            name = self.vocabulary.name(thing, self.kb) if self.vocabulary else thing
            raise UnknownState(f"I can't make the {name} {word}.")
        return atom

    def _placement(self, thing: str, preposition: str, place_frame: F.Frame) -> Condition:
        found = self._ground(place_frame, lambda _: True)
        if not found.candidates:
            raise GoalError(f"I don't know anything called '{_noun(place_frame)}' here.")
        place = found.candidates[0]
        if self.vocabulary is None:
            return Condition(PREPOSITIONS.get(preposition, preposition), (thing, place))
        atom = self.vocabulary.placement(thing, preposition, place, self.kb)
        if atom is None:
            raise GoalError(
                f"I can't make the {self.vocabulary.name(thing, self.kb)} be {preposition} "
                f"the {self.vocabulary.name(place, self.kb)}."
            )
        return atom

    def told(self, frame: F.Assertion | F.Statement, offers: list[Offer], said: list[str]) -> None:
        """A fact the person tells: where they are, or a state the robot may offer to change."""
        subject = _unwrap(frame.subject) if isinstance(frame, F.Assertion) else None
        prop = frame.property if isinstance(frame, F.Assertion) else {}
        if isinstance(subject, F.Speaker) and "preposition" in prop:
            if frame in self._places_told:
                return None  # read already, before the rest of the turn
            self._places_told.add(frame)
            kb = self.kb

            def is_place(thing: str) -> bool:
                return kb.types.is_a(kb[thing].type, "place")

            found = self._ground(prop["object"], is_place)
            for inner in _placed_objects(prop["object"]) if not found.candidates else ():
                found = self._ground(inner, is_place)  # "by the window at table 5": table 5
                if found.candidates:
                    break
            if found.candidates:
                self.context.speaker_place = found.candidates[0]
                name = self.vocabulary.name(found.candidates[0], kb) if self.vocabulary else ""
                said.append(messages.noted_place(name or found.candidates[0]))
            return None
        if self.vocabulary is not None:
            made = self.vocabulary.offer(frame, self.kb)
            if isinstance(made, Offer):
                offers.append(made)
            elif made:
                said.append(made)
        return None

    # --- sequences ------------------------------------------------------------------------
    def _sequence(self, parts: Sequence[Formula | None]) -> Formula | None:
        """The conjunction of what each part achieves, a later literal replacing earlier ones it
        undoes (what holds at the end of doing them in turn)."""
        kept: list[Formula] = []
        for part in parts:
            if part is None:
                continue
            new = _literals(part)
            if new is not None:
                kept = [k for k in kept if not self._undone(k, new)]
            kept.append(part)
        return conj(kept)

    def _undone(self, earlier: Formula, later: list[Condition]) -> bool:
        old = _literals(earlier)
        if old is None or len(old) != 1:
            return False
        e = old[0]
        for new in later:
            if (new.predicate, new.terms) == (e.predicate, e.terms):
                return True
            both = not new.negated and not e.negated
            if both and self.vocabulary is not None and self.vocabulary.supersedes(new, e):
                return True
        return False


# --- helpers ---------------------------------------------------------------------------------
_SENSING = {"see", "find", "detect", "notice", "hear", "spot", "observe", "sense"}


class _Bindings:
    """The bindings of a method call: one grounding per parameter, combined by how each
    description asks (a definite singular naming several things is a question)."""

    def __init__(self, options: list[tuple[Parameter, Grounding]], deriver: Deriver) -> None:
        self.options, self.deriver = options, deriver
        vocabulary, kb = deriver.vocabulary, deriver.kb
        for _, g in options:
            if g.wanted is not None and not g.indefinite and len(g.candidates) > g.wanted:
                names = [vocabulary.name(c, kb) if vocabulary else c for c in g.candidates]
                question = f"Which {g.noun} do you mean: {_or_list(names)}?"
                raise AmbiguousGoal(question, g.candidates)

    def formula(self, goal_of: Callable[[dict[str, str]], Formula]) -> Formula:
        def expand(i: int, binding: dict[str, str]) -> Formula:
            if i == len(self.options):
                return goal_of(dict(binding))
            param, g = self.options[i]
            parts = [expand(i + 1, {**binding, param.name: c}) for c in g.candidates]
            joined = disj(parts) if g.indefinite else conj(parts)
            return joined or _never()

        return expand(0, {})


SOURCES = ("from", "off", "off_of", "out_of", "away_from")  # what a thing is taken off or out of


def source_preposition(task: F.Task) -> str | None:
    """The preposition of a place a task takes something from ("take_off", "clear_from"), in
    words ("off", "out of"); None when its last argument is not such a place."""
    if len(task.args) < 2:
        return None
    return next(
        (p.replace("_", " ") for p in SOURCES if task.name.endswith(f"_{p}")),
        None,
    )


def _with_source(task: F.Task) -> F.Task:
    """A task whose last thing is said to be off or from a place ("clear the chips off table 1",
    the phrase read as describing the chips) as the task of taking it from there."""
    last = _unwrap(task.args[-1]) if len(task.args) == 1 else None
    if not isinstance(last, F.ObjectFrame) or source_preposition(task) is not None:
        return task
    for k, rel in enumerate(last.relations):
        if rel.preposition in SOURCES:
            bare = replace(last, relations=last.relations[:k] + last.relations[k + 1 :])
            return replace(task, name=f"{task.name}_{rel.preposition}", args=(bare, rel.object))
    return task


PLACED = frozenset({"at", "to", "on", "onto", "in", "into", "for", "by", "near", "beside"})


def _check(frame: F.Frame) -> bool:
    """A condition to test (not a fact told): an assertion, or its negation."""
    inner = frame.child if isinstance(frame, F.Not) else frame
    return isinstance(inner, F.Assertion) and not inner.told


def _placed_objects(frame: F.Frame) -> list[F.Frame]:
    """The places the phrases of place on an object name ("the customer at table 3")."""
    frame = _unwrap(frame)
    if not isinstance(frame, F.ObjectFrame):
        return []
    return [r.object for r in frame.relations if r.preposition in PLACED]


def _told_places(frame: F.Frame) -> list[F.Assertion]:
    """The "I am at P" facts a turn tells, wherever in it they are said."""
    return [
        f
        for f in F.walk(frame)
        if isinstance(f, F.Assertion)
        and f.told
        and isinstance(_unwrap(f.subject), F.Speaker)
        and "preposition" in f.property
    ]


def _placed(frame: F.Frame) -> list[list[F.Frame]]:
    """An object with a phrase of place ("the chips at table 3") as the object and the place."""
    frame = _unwrap(frame)
    if not isinstance(frame, F.ObjectFrame):
        return []
    out = []
    for k, rel in enumerate(frame.relations):
        if rel.preposition in PLACED:
            bare = replace(frame, relations=frame.relations[:k] + frame.relations[k + 1 :])
            out.append([bare, rel.object])
    return out


def _or_list(items: Sequence[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " or " + items[-1]


def _orders(args: list[F.Frame | str]) -> list[tuple[F.Frame | str, ...]]:
    """The arguments in the order given first, then the other orders ("serve table 2 a coffee")."""
    return list(dict.fromkeys(permutations(args))) if len(args) <= 3 else [tuple(args)]


def _unwrap(frame: F.Frame) -> F.Frame:
    """A resolved pronoun stands for its antecedent."""
    while isinstance(frame, F.Anaphora) and frame.resolved is not None:
        frame = frame.resolved
    return frame


def _with(args: list[F.Frame], index: int, item: F.Frame) -> tuple[F.Frame, ...]:
    out = list(args)
    out[index] = item
    return tuple(out)


def _literals(f: Formula) -> list[Condition] | None:
    """A conjunction of literals as conditions (None when it is anything else)."""
    if isinstance(f, Or):
        return None
    parts = f.children if isinstance(f, And) else (f,)
    out = []
    for p in parts:
        if isinstance(p, Atom):
            out.append(p.condition)
        elif isinstance(p, Not) and isinstance(p.child, Atom):
            c = p.child.condition
            out.append(Condition(c.predicate, c.terms, True))
        else:
            return None
    return out


def _not(f: Formula | None) -> Formula | None:
    return negate(f) if f is not None else None


def _never() -> Formula:
    raise GoalError("That asks for nothing I can bring about.")


def _noun(frame: F.Frame) -> str:
    return frame.noun if isinstance(frame, F.ObjectFrame) else str(frame)


def _words(task: F.Task) -> str:
    """The task as said: "juggle the oranges"."""
    return task.text or " ".join([task.verb, *(str(a) for a in task.args)])


def _best(problems: list[GoalError]) -> GoalError:
    """The most telling problem: a question about which thing first, else the first one."""
    for p in problems:
        if isinstance(p, AmbiguousGoal):
            return p
    return problems[0]
