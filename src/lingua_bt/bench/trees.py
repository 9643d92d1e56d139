"""``lingua bench trees``: what one tick of a compiled tree costs beside the same shape built from
plain py_trees behaviours, and what waiting triggers cost when nothing changes.

**Shapes** (``SHAPES``). Our side is compiled from frames by the real compiler and ticked with the
real runtime (grounding, method lookup, the Subtree's expansion) in a small world of blocks whose
primitives finish at once (``touch``), fail at once (``miss``) or keep running (``hold``), each
called on "the red block". The plain side has one py_trees node per node of ours once expanded: a
``Subtree`` is a memory ``Sequence`` with one child, a primitive is a ``Success`` / ``Failure`` /
``Running`` leaf, a loop is a ``Repeat``. Every shape restarts whenever it finishes, so a finished
``Subtree`` is started again on every tick, which is where a tree that rebuilds itself pays.

**Triggers** (``TRIGGERS``). The tabletop robot with M blocks (none of them red) and T "whenever"
triggers on a red block, in turn seen, in the bin and appearing, waiting in a Lingua root: the cost
of a tick per trigger, when nothing in the world changes ("idle") and when the gripper moves on
every tick ("moving": every condition must look again). For scale, a plain py_trees ``Parallel`` of
T ``Running`` leaves.

A trigger's figure is a tick of the root divided by the number of triggers, with the root's own
cost (the same root with no job, in the same world) shown beside it; the target is judged on the
cost each trigger adds to that, ``(tick - empty root) / T``.

Each figure is the median over ``repeats`` interleaved runs (ours and plain alternate, case by case)
of the mean time per tick over a timed stretch, after a few warm-up ticks (the first tick expands
the trees: that one-off cost is not a per-tick cost). Python's garbage collector stays on.
"""

from __future__ import annotations

import gc
import statistics
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import partial

import py_trees
from py_trees.common import ParallelPolicy, Status

from lingua_bt import frames as f
from lingua_bt.domains.base import Domain, primitive
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.memory.method import Method, Parameter
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.actions import Action
from lingua_bt.trees.compiler import compile_frame
from lingua_bt.trees.root import LinguaRoot
from lingua_bt.trees.runtime import Runtime, bind
from lingua_bt.world.kb import Thing

Behaviour = py_trees.behaviour.Behaviour
TARGET_RATIO = 2.0  # compiled ≤ 2× plain py_trees per tick, same shape
TARGET_TRIGGER_US = 2.0  # an idle waiting trigger costs ≤ 2 µs per tick


# --- the world the shapes run in ---------------------------------------------------------------
class Touch(Action):
    rerunnable = True
    primitive = "touch"

    def step(self) -> Status:
        return Status.SUCCESS


class Miss(Action):
    rerunnable = True
    primitive = "miss"

    def step(self) -> Status:
        return self.fail("missed")


class Hold(Action):
    rerunnable = True
    primitive = "hold"

    def step(self) -> Status:
        return Status.RUNNING


class Blocks(Domain):
    """A few coloured blocks and three primitives that take no simulated time."""

    name = "bench"

    def __init__(self, blocks: int = 10) -> None:
        self.blocks = blocks
        super().__init__()

    def type_parents(self) -> dict[str, str]:
        return {"object": "thing", "block": "object"}

    def build(self) -> None:
        for i in range(self.blocks):
            colour = "red" if i == 0 else "blue"
            self.kb.add(Thing(f"block_{i + 1}", "block", {"color": colour}, (0.1 * i, 0.0, 0.0)))

    def primitives(self) -> list[Method]:
        return [primitive(p, "x: block") for p in ("touch", "miss", "hold")]

    def action_classes(self) -> dict[str, type[Action]]:
        return {"touch": Touch, "miss": Miss, "hold": Hold}


RED_BLOCK = f.ObjectFrame("block", ("red",), "the", text="the red block")
X = f.Param("x", "block")


def call(label: str, arg: f.Frame = RED_BLOCK) -> f.Task:
    return f.Task(label, label, None, (arg,))


def composite(label: str, body: f.Frame) -> Method:
    return Method(label, (Parameter("x", "block"),), body=body)


def methods() -> list[Method]:
    """``nest_k(x)`` calls ``nest_{k-1}(x)`` down to ``touch``; ``level_k(x)`` touches and then
    calls ``level_{k-1}``, ``level_1`` touches and holds; ``pair(x)`` touches twice."""
    out = [composite("nest_1", call("touch", X))]
    out += [composite(f"nest_{k}", call(f"nest_{k - 1}", X)) for k in range(2, 36)]
    out.append(composite("level_1", f.Sequence((call("touch", X), call("hold", X)))))
    out += [
        composite(f"level_{k}", f.Sequence((call("touch", X), call(f"level_{k - 1}", X))))
        for k in (2, 3)
    ]
    out.append(composite("pair", f.Sequence((call("touch", X), call("touch", X)))))
    return out


def blocks_runtime(blocks: int = 10) -> Runtime:
    domain = Blocks(blocks)
    registry = MethodRegistry([*domain.primitives(), *methods()])
    return Runtime(domain.kb, registry, domain.clock, domain.action)


# --- plain py_trees mirrors --------------------------------------------------------------------
def plain_call(leaf: Behaviour) -> Behaviour:
    """What a Subtree is once expanded: one composite over its method's tree."""
    return py_trees.composites.Sequence("Subtree", memory=True, children=[leaf])


def success() -> Behaviour:
    return plain_call(py_trees.behaviours.Success("touch"))


def failure() -> Behaviour:
    return plain_call(py_trees.behaviours.Failure("miss"))


def plain_composite(
    kind: type[py_trees.composites.Sequence] | type[py_trees.composites.Selector],
    children: list[Callable[[], Behaviour]],
) -> Behaviour:
    return kind(kind.__name__, memory=True, children=[c() for c in children])


def plain_nest(depth: int) -> Behaviour:
    node = success()
    for _ in range(depth - 1):
        node = plain_call(node)
    return node


def plain_level(k: int) -> Behaviour:
    last = plain_call(py_trees.behaviours.Running("hold")) if k == 1 else plain_level(k - 1)
    steps = py_trees.composites.Sequence("Sequence", memory=True, children=[success(), last])
    return plain_call(steps)


def plain_repeat(child: Behaviour) -> Behaviour:
    return py_trees.decorators.Repeat("Repeat", child, -1)


# --- the shapes --------------------------------------------------------------------------------
@dataclass(frozen=True)
class Shape:
    name: str
    size: int
    frame: f.Frame  # what our tree is compiled from
    plain: Callable[[], Behaviour]  # the same shape in plain py_trees


def shapes(quick: bool) -> list[Shape]:
    wide = (10,) if quick else (10, 100, 1000)
    deep = (5,) if quick else (5, 20, 35)  # a call nests at most 40 deep (subtree.MAX_CALL_DEPTH)
    out = []
    for n in wide:
        out.append(
            Shape(
                "Sequence of finished Subtrees",
                n,
                f.Sequence(tuple(call("touch") for _ in range(n))),
                partial(plain_composite, py_trees.composites.Sequence, [success] * n),
            )
        )
    for n in wide:
        out.append(
            Shape(
                "Selector of failed Subtrees, then one that succeeds",
                n,
                f.Selector((*(call("miss") for _ in range(n - 1)), call("touch"))),
                partial(
                    plain_composite, py_trees.composites.Selector, [failure] * (n - 1) + [success]
                ),
            )
        )
    for d in deep:
        out.append(Shape("method nested d deep", d, call(f"nest_{d}"), partial(plain_nest, d)))
    out.append(Shape("running three-level method", 3, call("level_3"), lambda: plain_level(3)))
    out.append(
        Shape(
            "loop, body finishes every tick",
            1,
            f.Repeat(None, call("touch")),
            lambda: plain_repeat(success()),
        )
    )
    out.append(
        Shape(
            "loop, two-step method finishing every tick",
            2,
            f.Repeat(None, call("pair")),
            lambda: plain_repeat(
                plain_call(
                    py_trees.composites.Sequence(
                        "Sequence", memory=True, children=[success(), success()]
                    )
                )
            ),
        )
    )
    never = f.Assertion(RED_BLOCK, {"adjective": "wet"})  # never true in this world
    out.append(
        Shape(
            "until loop (condition false), body finishes every tick",
            1,
            f.Until(never, call("touch")),
            lambda: plain_repeat(
                py_trees.composites.Sequence(
                    "Sequence",
                    memory=True,
                    children=[
                        py_trees.decorators.Inverter("Inverter", py_trees.behaviours.Failure("C")),
                        success(),
                    ],
                )
            ),
        )
    )
    return out


# --- measuring ---------------------------------------------------------------------------------
def per_tick(tick: Callable[[], None], budget: float) -> float:
    """Mean seconds per call of ``tick`` over a stretch of at least ``budget`` seconds."""
    for _ in range(3):  # warm up: the first tick expands the tree
        tick()
    gc.collect()
    ticks, elapsed = 0, 0.0
    batch = 1
    while elapsed < budget:
        start = time.perf_counter()
        for _ in range(batch):
            tick()
        elapsed += time.perf_counter() - start
        ticks += batch
        batch *= 2
    return elapsed / ticks


def ticker(tree: Behaviour) -> Callable[[], None]:
    def tick() -> None:
        for _ in tree.tick():
            pass

    return tick


@dataclass
class Row:
    group: str  # "shape" or "triggers"
    case: str
    size: str
    ours_us: float  # per tick (for triggers: per tick and trigger, the root's own cost included)
    plain_us: float
    target: str
    met: bool
    root_us: float | None = None  # triggers: a tick of the same root with no job, same world
    scale: float = 1.0  # the number of triggers
    samples: dict[str, list[float]] = field(default_factory=dict, repr=False)

    @property
    def ratio(self) -> float:
        return self.ours_us / self.plain_us if self.plain_us else float("nan")

    @property
    def each_us(self) -> float:
        """Per trigger, beyond what the root costs with no job at all."""
        return self.ours_us - (self.root_us or 0.0) / self.scale


@dataclass
class Trial:
    """One case, each of its sides measured again and again."""

    label: tuple[str, str, str]
    sides: dict[str, Callable[[], None]]  # "ours", "plain", and for triggers "root"
    scale: float = 1.0  # divide a tick by this (the number of triggers)
    times: dict[str, list[float]] = field(default_factory=dict)


def shape_trial(shape: Shape) -> Trial:
    runtime = blocks_runtime()
    tree = compile_frame(shape.frame)
    bind(tree, runtime)
    sides = {"ours": ticker(tree), "plain": ticker(shape.plain())}
    return Trial(("shape", shape.name, str(shape.size)), sides)


def trigger_conditions() -> list[f.Frame]:
    """A red block seen, in the bin, appearing: a sensing state, a relation, an event."""
    red = f.ObjectFrame("block", ("red",), "a", text="a red block")
    bin_ = f.ObjectFrame("bin", (), "the", text="the bin")
    return [
        f.Task("see", "see", None, (red,)),
        f.Assertion(red, {"preposition": "in", "object": bin_}),
        f.Assertion(red, {"adjective": "appearing"}, event=True),
    ]


def trigger_trial(triggers: int, objects: int, moving: bool) -> Trial:
    domain = Tabletop()
    for i in range(objects):
        x, y = -0.45 + 0.9 * (i % 20) / 20, -0.35 + 0.7 * (i // 20) / 10
        domain.kb.add(Thing(f"block_{i + 1}", "block", {"color": "blue"}, (x, y, 0.0)))
    runtime = Runtime(domain.kb, MethodRegistry(domain.primitives()), domain.clock, domain.action)
    root, empty = LinguaRoot(), LinguaRoot()
    root.setup(runtime=runtime)
    empty.setup(runtime=runtime)
    body = f.Task("put_in", "put", None, (f.Anaphora("it"), f.ObjectFrame("bin", (), "the")))
    conditions = trigger_conditions()
    for i in range(triggers):
        root.push(compile_frame(f.When(conditions[i % len(conditions)], body, persistent=True)))
    gripper = domain.kb["gripper"]
    spots = [(0.0, 0.0, 0.3), (0.0, 0.0, 0.31)]

    def ticking(tree: LinguaRoot) -> Callable[[], None]:
        def tick() -> None:
            if moving:  # the arm moves a little: everything a condition reads may have changed
                gripper.position = spots[int(gripper.position[2] < 0.305)]
            tree.tick_once()

        return tick

    leaves = [py_trees.behaviours.Running(f"wait {i}") for i in range(triggers)]
    parallel = py_trees.composites.Parallel(
        "Parallel", policy=ParallelPolicy.SuccessOnAll(), children=leaves
    )
    what = "moving" if moving else "idle"
    label = ("triggers", f"{triggers} triggers, {what}", f"{objects} objects")
    sides = {"ours": ticking(root), "plain": ticker(parallel), "root": ticking(empty)}
    return Trial(label, sides, scale=float(triggers))


def trigger_sizes(quick: bool) -> list[tuple[int, int, bool]]:
    if quick:
        return [(t, m, moving) for moving in (False, True) for t, m in ((1, 1), (3, 10))]
    idle = [(t, m, False) for t in (1, 10, 100) for m in (1, 50, 200)]
    return idle + [(t, m, True) for t in (10, 100) for m in (1, 200)]


def run(quick: bool = False, repeats: int = 3, budget: float | None = None) -> list[Row]:
    """Measure every case ``repeats`` times, interleaved, and return one row per case."""
    budget = budget if budget is not None else (0.01 if quick else 0.05)
    trials = [shape_trial(s) for s in shapes(quick)]
    trials += [trigger_trial(t, m, moving) for t, m, moving in trigger_sizes(quick)]
    for r in range(max(1, repeats)):
        for trial in trials:
            names: Sequence[str] = list(trial.sides)
            for side in names if r % 2 == 0 else reversed(names):
                seconds = per_tick(trial.sides[side], budget)
                scale = 1.0 if side == "root" else trial.scale
                trial.times.setdefault(side, []).append(seconds * 1e6 / scale)
    return [row(t) for t in trials]


def row(trial: Trial) -> Row:
    group, case, size = trial.label
    ours = statistics.median(trial.times["ours"])
    plain = statistics.median(trial.times["plain"])
    root = statistics.median(trial.times["root"]) if "root" in trial.times else None
    out = Row(group, case, size, ours, plain, "-", True, root, trial.scale, dict(trial.times))
    if group == "shape":
        out.target, out.met = f"≤ {TARGET_RATIO:g}× plain", ours <= TARGET_RATIO * plain
    elif "idle" in case:  # moving: reported for scale, no target
        out.target, out.met = f"≤ {TARGET_TRIGGER_US:g} µs each", out.each_us <= TARGET_TRIGGER_US
    return out
