"""Subtree: a task node that becomes the tree of its method when it starts.

At ``initialise`` a Subtree grounds its arguments, looks its method up in the registry by label and
argument types, binds the parameters and expands to::

    Effects(E)                          # a taught method whose effects E all hold already
    Sequence(Preconditions(P), body)    # otherwise, with preconditions
    body                                # neither

Whether the work is skipped is decided once, when the call starts (the effects E of a method with
conditional effects include those whose conditions hold then: a red block is put away when it is in
the bin): once begun, every step runs
(``pick_up`` still lifts the block home after the grasp has made ``holding`` true). Only taught
(composite) methods are skipped: a primitive is one act, done when asked ("ring the bell" rings
it although it has rung before), and a call the person asked to repeat (``redo``: the body of a
loop, "again") always runs. An indefinite argument ("a block") picks, among the things it could
mean, one for which the work is not done yet, and never one in ``avoid`` (the things earlier runs
of a repeat used: "put a block in the bin three times" takes three blocks). An argument whose
parameter is of type ``name``
(``is(x: spot, name: name)``: "this is the kitchen") is not grounded: the noun is passed on as the
id of the thing it is about to name. ``body`` is the domain action of a primitive or the
compiled body of a composite method. An argument that grounds to several objects where the method
takes one expands into one call per object. The children are cleared at ``terminate``.

Every run is decided afresh against the world as it is then, but nothing is built twice for the
same situation. A start in the situation of the previous one (the same runtime, knowledge-base and
method-registry versions, ``redo`` and ``avoid``, and nothing volatile read: see ``world.kb``)
would ground, look up and bind exactly as before, so it runs the previous expansion again, reset
by ``fresh_run``; a prohibition given since is still checked. Otherwise the call is expanded again,
and the tree of a method for the same bound arguments (described the same way, with the same
outcome of the effects check) is taken from the ``KEPT_TREES`` this call keeps rather than built
again: building py_trees nodes (each draws a ``uuid4``) is most of what a rebuilt tree costs. Only
trees whose every node can run again are kept (``trees.runtime.rerunnable``).

Problems (nothing to ground, an ambiguous reference, an unknown task) are reported as FAILURE with a
``feedback_message``, unless the session installed a hook that turns them into dialogue (a
Disambiguate or LearnMethod node, see ``Runtime.hooks``).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, replace

import py_trees
from py_trees.common import Status

from lingua_bt import messages
from lingua_bt.frames import Anaphora, Frame, ObjectFrame, Param, Ref, Task, map_frames
from lingua_bt.memory.method import NAME_TYPE, Condition, Method
from lingua_bt.trees.conditions import Holds, atoms_hold
from lingua_bt.trees.disambiguate import Disambiguate
from lingua_bt.trees.failure import failure_reason
from lingua_bt.trees.naming import subtree_notation, task_words
from lingua_bt.trees.runtime import Runtime, UsesRuntime, bind, forbidden, fresh_run, rerunnable
from lingua_bt.world.grounding import Grounding, ground
from lingua_bt.world.kb import KnowledgeBase

Behaviour = py_trees.behaviour.Behaviour
RUNNING, SUCCESS, FAILURE = Status.RUNNING, Status.SUCCESS, Status.FAILURE  # looked up once
MAX_CALL_DEPTH = 40  # methods calling methods: deeper than any lesson, far below the stack limit


class Expansion(Exception):
    """Raised inside ``Subtree.expand`` to fail with a message (never escapes the node)."""


KEPT_TREES = 4  # built trees a call keeps, for the (method, arguments) it was last expanded to


@dataclass(frozen=True)
class Start:
    """What one start of a Subtree read and what it expanded to, so that a start in the same
    situation runs the same tree again."""

    runtime: Runtime
    kb: KnowledgeBase
    version: int  # the knowledge base's
    methods: int  # the method registry's
    redo: bool
    avoid: frozenset[str]
    hook: object  # the preconditions hook the tree was built with
    child: py_trees.behaviour.Behaviour
    method: Method | None
    call: tuple[str, tuple[str, ...]] | None  # (label, ids), checked against prohibitions
    picked: tuple[str, ...]
    already: bool
    effects: tuple[Condition, ...]

    def same_situation(self, rt: Runtime, redo: bool, avoid: frozenset[str]) -> bool:
        return (
            self.runtime is rt
            and self.kb is rt.kb
            and self.version == rt.kb.version
            and self.methods == rt.methods.version
            and self.redo == redo
            and self.avoid == avoid
            and self.hook is rt.hooks.get("preconditions")
        )


class Subtree(UsesRuntime, py_trees.composites.Composite):
    """A call of a method by label, with description arguments."""

    rerunnable = True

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
        self.last: Start | None = None  # the previous start, to run again in the same situation
        self.trees: dict[tuple[object, ...], tuple[object, ...]] = {}  # key -> (anchors..., tree)
        self._kept = False  # this start's tree may run again (it was built or taken rerunnable)
        self._bound = False  # this start's tree was set up with the runtime already
        self._call: tuple[str, tuple[str, ...]] | None = None
        self.each: ForEach | None = None  # the last run's one call per thing, once it ended

    def notation(self) -> str:
        return subtree_notation(self.task)

    def rerun(self) -> None:
        """Back to a call not yet made (inside a tree that runs again), keeping what it built."""
        self.method, self.problem = None, ""
        self.picked, self.already, self.effects = (), False, []
        self.achieved, self.lesson, self.started = [], False, 0

    # --- lifecycle -----------------------------------------------------------------------
    def initialise(self) -> None:
        self.remove_all_children()
        self.method, self.problem, self.feedback_message = None, "", ""
        self.picked, self.already, self.effects = (), False, []
        self.started += 1
        if self.resume():
            return
        rt = self.rt
        version, methods, reads = rt.kb.version, rt.methods.version, rt.kb.volatile_reads
        self._kept, self._bound, self._call, self.last = False, False, None, None
        try:
            child = self.expand()
        except Expansion as why:
            self.problem = str(why)
            return
        self.add_child(child)
        if not self._bound:
            bind(child, self.runtime)
        if self._kept and rt.kb.volatile_reads == reads:
            self.last = Start(
                rt,
                rt.kb,
                version,
                methods,
                self.redo,
                self.avoid,
                rt.hooks.get("preconditions"),
                child,
                self.method,
                self._call,
                self.picked,
                self.already,
                tuple(self.effects),
            )

    def resume(self) -> bool:
        """Run the previous expansion again if this start is in the same situation."""
        last, rt = self.last, self.rt
        if last is None or not last.same_situation(rt, self.redo, self.avoid):
            return False
        if last.call is not None and rt.prohibited and forbidden(rt, *last.call) is not None:
            return False  # told not to since: expand again, to refuse
        fresh_run(last.child)
        if last.call is not None:
            self.acted_on(list(last.call[1]))
        self.method, self.picked, self.already = last.method, last.picked, last.already
        self.effects = list(last.effects)
        self.add_child(last.child)
        return True

    def named_task(self) -> Task:
        """The task as the person can follow it afterwards: a pronoun it was called with ("put it
        in the box", said by a trigger or bound to the topic) named by the thing it stood for
        ("put the blue block in the box")."""
        if self._call is None or not any(isinstance(a, (Anaphora, Ref)) for a in self.task.args):
            return self.task
        kb = self.rt.kb
        args = tuple(
            Ref((i,), kb[i].describe()) if isinstance(a, (Anaphora, Ref)) and i in kb else a
            for a, i in zip(self.task.args, self._call[1], strict=False)
        )
        return replace(self.task, args=args, text="")

    def acted_on(self, ids: list[str]) -> None:
        hook = self.rt.hooks.get("acted_on")  # the dialogue follows what is acted on ("it")
        if callable(hook):
            hook(self, ids)

    def reuse(
        self, key: tuple[object, ...], anchors: tuple[object, ...], build: Callable[[], Behaviour]
    ) -> Behaviour:
        """The tree this call built for ``key`` (reset to run again), or a new one. ``anchors``
        are the objects the key names by identity (a method), held so their ids stay unique."""
        kept = self.trees.pop(key, None)
        if kept is not None and all(a is b for a, b in zip(kept, anchors, strict=False)):
            tree = kept[-1]
            assert isinstance(tree, py_trees.behaviour.Behaviour)
            fresh_run(tree)
            self._bound = True
        else:
            tree = build()
            if not rerunnable(tree):
                return tree
        self.trees[key] = (*anchors, tree)
        while len(self.trees) > KEPT_TREES:
            del self.trees[next(iter(self.trees))]
        self._kept = True
        return tree

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status is not RUNNING:
            self.initialise()
        if self.problem:
            self.feedback_message = self.problem
            self.stop(Status.FAILURE)
            yield self
            return
        child = self.children[0]
        yield from child.tick()
        new_status = child.status
        if new_status is FAILURE:
            # Follow the failed path now: the expansion is cleared when this node stops.
            self.feedback_message = failure_reason(child) or self.feedback_message
        if new_status is SUCCESS:
            self.achieved.extend(self.effects)
            if isinstance(child, (ForEach, Disambiguate)):  # the call(s) made in our place
                self.achieved.extend(a for c in child.children for a in getattr(c, "achieved", ()))
                self.lesson |= any(getattr(c, "lesson", False) for c in child.children)
        if new_status is not RUNNING:
            self.stop(new_status)
        self.status = new_status
        yield self

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID:
            for child in self.children:
                child.stop(Status.INVALID)
        each = self.children[0] if self.children else None
        self.each = each if isinstance(each, ForEach) else None  # kept to say what it did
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
        self._call = (label, tuple(ids))
        self.acted_on(ids)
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
        kb = self.rt.kb
        nouns = tuple(kb[i].describe() for i in grounding.chosen)

        def build() -> Behaviour:
            calls = []
            for thing_id, noun in zip(grounding.chosen, nouns, strict=True):
                args = list(self.task.args)
                args[index] = Ref((thing_id,), noun)
                task = Task(
                    self.task.name,
                    self.task.verb,
                    self.task.particle,
                    tuple(args),
                    text=self.task.text,
                )
                calls.append(Subtree(task))
            return ForEach(calls, index)

        return self.reuse(("each", index, grounding.chosen, nouns), (), build)

    def method_tree(self, method: Method, ids: list[str]) -> py_trees.behaviour.Behaviour:
        kb = self.rt.kb
        binding = {p.name: i for p, i in zip(method.params, ids, strict=True)}
        # a conditional effect counts when its conditions hold now
        self.effects = method.effects_now(
            binding, lambda c: kb.holds(c.predicate, *c.terms[:2]) != c.negated
        )
        skippable = method.primitive is None and self.effects and not self.redo
        self.already = bool(skippable and not atoms_hold(kb, self.effects))
        hook = self.rt.hooks.get("preconditions")
        # what the tree is built from: the method, its arguments as they are described (a body
        # names them so) and typed (a domain picks its action by type), the effects check, the hook
        described = tuple((kb[i].describe(), kb[i].type) if i in kb else (i, "") for i in ids)
        key = (id(method), tuple(ids), described, self.already, tuple(self.effects), id(hook))
        return self.reuse(key, (method, hook), lambda: self.build(method, ids, binding, hook))

    def build(
        self, method: Method, ids: list[str], binding: dict[str, str], hook: object
    ) -> Behaviour:
        from lingua_bt.trees.compiler import compile_frame  # bodies hold Subtrees: mutual recursion

        if self.already:
            return Holds("effects", self.effects)
        if method.primitive is not None:
            body = self.rt.actions(method.primitive, ids)
        else:
            assert method.body is not None
            body = compile_frame(bind_parameters(method.body, binding, self.rt.kb))
        preconditions = [c.bind(binding) for c in method.preconditions]
        if preconditions:
            check = hook(preconditions) if callable(hook) else Holds("preconditions", preconditions)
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
    the reasons, if any call failed. It keeps which calls failed, so that a partial success can
    be said as one ("I put two of the three blocks in the box, but not the red block: ...")."""

    rerunnable = True

    def __init__(self, calls: Sequence[py_trees.behaviour.Behaviour], index: int = 0) -> None:
        super().__init__(name="ForEach", children=list(calls))
        self.index = index  # the argument each call takes one thing of
        self.next = 0
        self.reasons: list[str] = []
        self.failed: list[py_trees.behaviour.Behaviour] = []

    def rerun(self) -> None:
        self.next, self.reasons, self.failed = 0, [], []

    def initialise(self) -> None:
        self.next, self.reasons, self.failed = 0, [], []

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
                self.failed.append(child)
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
