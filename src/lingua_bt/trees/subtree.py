"""Subtree: a task node that becomes the tree of its method when it starts.

At ``initialise`` a Subtree grounds its arguments, looks its method up in the registry by label and
argument types, binds the parameters and expands to::

    Effects(E)                          # a taught method whose effects E all hold already
    Sequence(Preconditions(P), body)    # otherwise, with preconditions
    body                                # neither

Whether the work is skipped is decided once, when the call starts (the effects E of a method with
conditional effects include those whose conditions hold then: a red block is put away when it is in
the bin): once begun, every step runs (``pick_up`` still lifts the block home after the grasp has
made ``holding`` true). Only taught (composite) methods are skipped: a primitive is one act, done
when asked ("ring the bell" rings it although it has rung before), and a call the person asked to
repeat (``redo``: the body of a loop, "again") always runs. An indefinite argument ("a block")
picks, among the things it could mean, one for which the work is not done yet, and never one in
``avoid`` (the things earlier runs of a repeat used: "put a block in the bin three times" takes
three blocks). An argument whose parameter is of type ``name`` (``is(x: spot, name: name)``: "this
is the kitchen") is not grounded: the noun is passed on as the id of the thing it is about to name.
``body`` is the domain action of a primitive or the compiled body of a composite method. An
argument that grounds to several objects where the method takes one expands into one call per
object. The children are cleared at ``terminate``, so every run expands afresh against the world as
it is then.

Problems (nothing to ground, an ambiguous reference, an unknown task) are reported as FAILURE with a
``feedback_message``, unless the session installed a hook that turns them into dialogue (a
Disambiguate or LearnMethod node, see ``Runtime.hooks``).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import replace

import py_trees
from py_trees.common import Status

from lingua_bt import messages
from lingua_bt.frames import Frame, ObjectFrame, Param, Ref, Task, map_frames
from lingua_bt.memory.method import NAME_TYPE, Condition, Method
from lingua_bt.trees.conditions import Holds, atoms_hold
from lingua_bt.trees.disambiguate import Disambiguate
from lingua_bt.trees.failure import failure_reason
from lingua_bt.trees.naming import arg_text, task_words
from lingua_bt.trees.runtime import UsesRuntime, bind, forbidden
from lingua_bt.world.grounding import Grounding, ground
from lingua_bt.world.kb import KnowledgeBase

MAX_CALL_DEPTH = 40  # methods calling methods: deeper than any lesson, far below the stack limit


class Expansion(Exception):
    """Raised inside ``Subtree.expand`` to fail with a message (never escapes the node)."""


def subtree_notation(task: Task) -> str:
    return f'Subtree("{task.name}"' + "".join(f', "{arg_text(a)}"' for a in task.args) + ")"


class Subtree(UsesRuntime, py_trees.composites.Composite):
    """A call of a method by label, with description arguments."""

    def __init__(self, task: Task) -> None:
        super().__init__(name=subtree_notation(task))
        self.task = task
        self.method: Method | None = None
        self.problem = ""
        self.redo = "again" in task.adverbs  # set by loops too: never skip for effects
        self.avoid: frozenset[str] = frozenset()  # things an indefinite argument must not pick
        self.picked: tuple[str, ...] = ()  # what the indefinite arguments picked this run
        self.already = False  # this run was skipped: its effects held when it started
        self.effects: list[Condition] = []  # this run's bound effects
        self.achieved: list[Condition] = []  # effects of every run that succeeded, in order
        self.lesson = False  # the person taught how to do it (the lesson said "OK, now I know")
        self.started = 0  # how many times it has started (a run stopped half way counts)

    def notation(self) -> str:
        return subtree_notation(self.task)

    # --- lifecycle -----------------------------------------------------------------------
    def initialise(self) -> None:
        self.remove_all_children()
        self.method, self.problem, self.feedback_message = None, "", ""
        self.picked, self.already, self.effects = (), False, []
        self.started += 1
        try:
            child = self.expand()
        except Expansion as why:
            self.problem = str(why)
            return
        self.add_child(child)
        bind(child, self.runtime)

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        if self.problem:
            self.feedback_message = self.problem
            self.stop(Status.FAILURE)
            yield self
            return
        child = self.children[0]
        yield from child.tick()
        new_status = child.status
        if new_status == Status.FAILURE:
            # Follow the failed path now: the expansion is cleared when this node stops.
            self.feedback_message = failure_reason(child) or self.feedback_message
        if new_status == Status.SUCCESS:
            self.achieved.extend(self.effects)
            if isinstance(child, (ForEach, Disambiguate)):  # the call(s) made in our place
                self.achieved.extend(a for c in child.children for a in getattr(c, "achieved", ()))
                self.lesson |= any(getattr(c, "lesson", False) for c in child.children)
        if new_status != Status.RUNNING:
            self.stop(new_status)
        self.status = new_status
        yield self

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID:
            for child in self.children:
                child.stop(Status.INVALID)
        self.remove_all_children()

    def tip(self) -> py_trees.behaviour.Behaviour | None:
        return self.children[0].tip() if self.children else self

    # --- expansion -----------------------------------------------------------------------
    def expand(self) -> py_trees.behaviour.Behaviour:
        rt = self.rt
        if self.call_depth() > MAX_CALL_DEPTH:  # a recursion that no check caught before
            raise Expansion(messages.calls_too_deep(task_words(self.task), MAX_CALL_DEPTH))
        label = self.resolve_label(len(self.task.args))
        if label is None:
            hook = rt.hooks.get("unknown_task")
            node = hook(self) if hook else None
            if node is not None:
                self.lesson = True
                return node
            raise Expansion(messages.unknown_task(task_words(self.task)))
        names = rt.methods.name_slots(label, len(self.task.args))
        groundings = [
            name_grounding(a) if i in names else ground(a, rt.kb)
            for i, a in enumerate(self.task.args)
        ]
        groundings = [self.prefer(label, i, g, groundings) for i, g in enumerate(groundings)]
        for index, grounding in enumerate(groundings):
            if not grounding.ok:
                hook = rt.hooks.get("grounding")
                node = hook(self, index, grounding) if hook else None
                if node is not None:
                    return node
                raise Expansion(grounding_problem(grounding, self.task.args[index]))
        for index, grounding in enumerate(groundings):
            if len(grounding.chosen) > 1:
                return self.one_call_each(index, grounding)
        ids = [g.chosen[0] for g in groundings]
        acted_on = rt.hooks.get("acted_on")  # the dialogue follows what is acted on ("it")
        if acted_on is not None:
            acted_on(self, ids)
        broken = forbidden(rt, label, ids)
        if broken is not None:
            raise Expansion(messages.told_not_to(broken))
        types = [NAME_TYPE if n in names else rt.kb[i].type for n, i in enumerate(ids)]
        method = rt.methods.lookup(label, types, rt.kb.types)
        if method is None:
            # A known label but no overload for these types: the dialogue may learn one.
            hook = rt.hooks.get("unknown_task")
            node = hook(self) if hook else None
            if node is not None:
                self.lesson = True
                return node
            things = " and ".join(rt.kb[i].describe() if i in rt.kb else i for i in ids)
            raise Expansion(f"I know how to {label.replace('_', ' ')}, but not with {things}.")
        self.method = method
        self.picked = tuple(i for a, i in zip(self.task.args, ids, strict=True) if any_one_of(a))
        return self.method_tree(method, ids)

    def prefer(
        self, label: str, index: int, grounding: Grounding, groundings: list[Grounding]
    ) -> Grounding:
        """An indefinite argument's candidates without the avoided ones, those for which the
        work is not done yet first; none left is a problem of its own ("I've used them all")."""
        if not grounding.indefinite or not grounding.candidates:
            return grounding
        avoid = self.avoid if any_one_of(self.task.args[index]) else frozenset()
        left = tuple(c for c in grounding.candidates if c not in avoid)
        if not left:
            raise Expansion(messages.none_left(grounding.noun, len(grounding.candidates)))
        others = [g.chosen[0] if g.ok and g.chosen else "" for g in groundings]

        def done(candidate: str) -> bool:
            ids = [candidate if i == index else o for i, o in enumerate(others)]
            if not all(ids) or not all(i in self.rt.kb for i in ids):
                return False
            types = [self.rt.kb[i].type for i in ids]
            method = self.rt.methods.lookup(label, types, self.rt.kb.types)
            if method is None or not method.effects:
                return False
            binding = {p.name: i for p, i in zip(method.params, ids, strict=True)}
            return not atoms_hold(self.rt.kb, [c.bind(binding) for c in method.effects])

        return replace(grounding, candidates=tuple(sorted(left, key=done)))

    def call_depth(self) -> int:
        """How many Subtrees enclose this one (itself included)."""
        depth = 0
        node: py_trees.behaviour.Behaviour | None = self
        while node is not None:
            depth += isinstance(node, Subtree)
            node = node.parent
        return depth

    def resolve_label(self, arity: int) -> str | None:
        """The task's own label, or the one method label that extends it with a preposition
        ("move home" is ``move_to``), when that is unambiguous."""
        return self.rt.methods.resolve(self.task.name, arity)

    def one_call_each(self, index: int, grounding: Grounding) -> py_trees.behaviour.Behaviour:
        calls = []
        for thing_id in grounding.chosen:
            args = list(self.task.args)
            args[index] = Ref((thing_id,), self.rt.kb[thing_id].describe())
            calls.append(
                Subtree(
                    Task(
                        self.task.name,
                        self.task.verb,
                        self.task.particle,
                        tuple(args),
                        text=self.task.text,
                    )
                )
            )
        return ForEach(calls)

    def method_tree(self, method: Method, ids: list[str]) -> py_trees.behaviour.Behaviour:
        from lingua_bt.trees.compiler import compile_frame  # bodies hold Subtrees: mutual recursion

        binding = {p.name: i for p, i in zip(method.params, ids, strict=True)}
        if method.primitive is not None:
            body = self.rt.actions(method.primitive, ids)
        else:
            assert method.body is not None
            body = compile_frame(bind_parameters(method.body, binding, self.rt.kb))
        preconditions = [c.bind(binding) for c in method.preconditions]
        kb = self.rt.kb  # a conditional effect counts when its conditions hold now
        self.effects = method.effects_now(
            binding, lambda c: kb.holds(c.predicate, *c.terms[:2]) != c.negated
        )
        skippable = method.primitive is None and self.effects and not self.redo
        if skippable and not atoms_hold(self.rt.kb, self.effects):
            self.already = True
            return Holds("effects", self.effects)
        if preconditions:
            hook = self.rt.hooks.get("preconditions")
            check = hook(preconditions) if hook else Holds("preconditions", preconditions)
            return py_trees.composites.Sequence("Sequence", memory=True, children=[check, body])
        return body


# Determiners that leave the choice to the robot: a repeat picks a fresh thing for them each run
# ("put a block in the bin three times"), never for a bare name ("keep moving home").
ANY_ONE = {"a", "an", "another", "any", "some"}


def any_one_of(frame: Frame) -> bool:
    """Is the argument "a/any/another <noun>", any one thing of a kind?"""
    return isinstance(frame, ObjectFrame) and frame.determiner in ANY_ONE


def name_grounding(frame: Frame) -> Grounding:
    """The argument of a ``name`` parameter: the noun itself is the id of the thing it is about to
    name ("the kitchen" stands for ``kitchen``; "the living room" for ``living_room``). Something
    already bound (a Ref) keeps its id; a frame of another kind names nothing."""
    if isinstance(frame, ObjectFrame):
        return Grounding(frame.noun, (frame.noun.replace(" ", "_"),), 1)
    if isinstance(frame, Ref):
        return Grounding(frame.noun, frame.ids, len(frame.ids))
    return Grounding(str(frame), (), 1)


def bind_parameters(body: Frame, binding: dict[str, str], kb: KnowledgeBase) -> Frame:
    """A method body with each ``param`` frame replaced by the object its parameter is bound to
    (described as that thing is: "red block")."""

    def substitute(frame: Frame) -> Frame:
        if isinstance(frame, Param) and frame.name in binding:
            thing_id = binding[frame.name]
            return Ref((thing_id,), kb[thing_id].describe() if thing_id in kb else frame.noun)
        return frame

    return map_frames(body, substitute)


def grounding_problem(grounding: Grounding, described: Frame | None = None) -> str:
    """Why a grounding is not usable, in words ("I can't see a green block.")."""
    if grounding.unresolved is not None:
        return messages.dont_know_referent(grounding.unresolved)
    if grounding.status == "none":
        if isinstance(described, ObjectFrame) and described.noun == grounding.noun:
            return messages.cannot_see(" ".join([*described.adjectives, described.noun]))
        return messages.cannot_see(grounding.noun)
    if grounding.status == "too_few":
        return messages.too_few(grounding.noun, len(grounding.candidates), grounding.wanted or 0)
    return messages.ambiguous_plain(
        grounding.noun, len(grounding.candidates), grounding.wanted or 1
    )


class ForEach(py_trees.composites.Composite):
    """One call per object ("put all the blocks in the bin"): every call is tried, in order, even
    after one fails, so one unreachable block does not stop the others; it fails at the end, with
    the reasons, if any call failed."""

    def __init__(self, calls: Sequence[py_trees.behaviour.Behaviour]) -> None:
        super().__init__(name="ForEach", children=list(calls))
        self.next = 0
        self.reasons: list[str] = []

    def initialise(self) -> None:
        self.next, self.reasons = 0, []

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        while self.next < len(self.children):
            child = self.children[self.next]
            yield from child.tick()
            if child.status == Status.RUNNING:
                self.status = Status.RUNNING
                yield self
                return
            if child.status == Status.FAILURE:
                self.reasons.append(failure_reason(child))
            self.next += 1
        status = Status.FAILURE if self.reasons else Status.SUCCESS
        self.feedback_message = " ".join(dict.fromkeys(r for r in self.reasons if r))
        self.stop(status)
        self.status = status
        yield self

    def tip(self) -> py_trees.behaviour.Behaviour | None:
        if self.next < len(self.children):
            return self.children[self.next].tip()
        return self
