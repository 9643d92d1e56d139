"""Semantics: a lark Transformer, one method per grammar rule, building drafts from the parse tree.

Drafts (``drafts.py``) are close to frames but keep what later decisions need: token spans, the
prepositional phrases still unattached, unresolved pronouns. ``interpretation/builder.py`` turns
drafts into frames (attachment scoring, anaphora, ellipsis). Keeping this step free of those
decisions means a method here only has to say what its rule means locally. The rules of noun
phrases (``noun_phrases.py``) and of conditions (``conditions.py``) are mixins over ``Rules``
(``rules.py``: the lattice, the words, the chosen reading of a token), so this module holds the
top level, control structures, post-modifiers and tasks.
"""

from __future__ import annotations

from typing import Any

from lark import Token, Transformer

from lingua_bt.language.semantics.conditions import ConditionRules, arrival_place
from lingua_bt.language.semantics.drafts import (
    NP,
    PP,
    Cond,
    Control,
    CorrectionD,
    Dialogue,
    ForgetD,
    NPList,
    Pred,
    QuestionD,
    RedoD,
    SceneD,
    Seq,
    StatementD,
    TaskD,
)
from lingua_bt.language.semantics.gapping import ungap
from lingua_bt.language.semantics.noun_phrases import NounPhraseRules, _int
from lingua_bt.language.semantics.rules import end_of, start_of


class Semantics(NounPhraseRules, ConditionRules, Transformer[Token, Any]):
    """Builds drafts for one utterance (``Rules`` holds its lattice, words and vocabulary)."""

    # ---- top level -----------------------------------------------------------------------------

    def start(self, c: list[Any]) -> Any:
        parts = [x for x in c if not isinstance(x, (Token, str)) or isinstance(x, Dialogue)]
        if len(parts) == 2 and isinstance(parts[0], SceneD):
            # the scene first, so the instruction's pronouns see its objects
            return Seq([parts[0], parts[1]], ["seq"])
        return parts[0]

    def scene(self, c: list[Any]) -> SceneD:
        return SceneD(c[-1])

    def lead(self, c: list[Any]) -> str:
        return "lead"

    def dialogue(self, c: list[Token]) -> Dialogue:
        kinds = [t.value for t in c if t.type == "DIALOG"]
        return Dialogue(kinds[-1])

    def question_how(self, c: list[Any]) -> QuestionD:
        return QuestionD(
            "how", next(x for x in c if isinstance(x, Seq)), self.text(0, len(self.words))
        )

    def question_what_doing(self, c: list[Any]) -> QuestionD:
        return QuestionD("what_doing", None, self.text(0, len(self.words)))

    def forget(self, c: list[Any]) -> QuestionD:
        return QuestionD("forget", next(x for x in c if isinstance(x, Seq)), "")

    def forget_last(self, c: list[Token]) -> ForgetD:
        return ForgetD(str(self.alt(c[0]).value))

    def redo(self, c: list[Token]) -> RedoD:
        return RedoD(int(self.alt(c[0]).value))

    # ---- corrections of a lesson -----------------------------------------------------------

    def correction_no(self, c: list[Any]) -> Any:
        """ "no, move to the bin": the step replaces the last one (and answers no)."""
        body = next(x for x in c if isinstance(x, Seq))
        if self.alt(c[0]).value != "negative":
            return body  # "ok, move home": just the instruction
        return CorrectionD("replace", body, says_no=True)

    def correction_replace(self, c: list[Any]) -> CorrectionD:
        return CorrectionD("replace", next(x for x in c if isinstance(x, Seq)))

    def correction_undo(self, c: list[Token]) -> CorrectionD:
        undo = next(t for t in c if t.type == "UNDO")
        says_no = any(t.type == "DIALOG" and self.alt(t).value == "negative" for t in c)
        return CorrectionD(str(self.alt(undo).value), None, says_no=says_no)

    def statement(self, c: list[Any]) -> StatementD:
        return StatementD("is", c[0], c[2])

    def told(self, c: list[Any]) -> Cond:
        cond = Cond(
            "be", c[0], c[-1], negated=any(isinstance(t, Token) and t.type == "NOT" for t in c)
        )
        cond.told = True
        return cond

    def told_perfect(self, c: list[Any]) -> Cond:
        cond = self.cond_perfect(c)  # "the bell has rung" said (or asked: "has the bell rung?")
        cond.told = True
        return cond

    def fragment(self, c: list[Any]) -> NP | NPList:
        return c[0]  # type: ignore[no-any-return]

    # ---- control -------------------------------------------------------------------------------

    def seq(self, c: list[Any]) -> Seq:
        items: list[Any] = []
        conns: list[str] = []
        for x in c:
            if isinstance(x, Token) and x.type == "GAPAND":
                x = "seq"  # "... and the blue one in the box"
            if isinstance(x, str):
                if len(items) > len(conns):
                    conns.append(x)
            elif items:
                items.append(ungap(x, items[-1]))
            else:
                items.append(x)
        conns = conns[: len(items) - 1]
        for k, conn in enumerate(conns):
            before, after = items[k], items[k + 1]
            # "never touch the knife or open the oven": neither is done
            negated_before = isinstance(before, TaskD) and before.negated
            if conn == "or" and negated_before and isinstance(after, TaskD) and not after.negated:
                after.negated, conns[k] = True, "seq"
        return Seq(items, conns)

    def gap(self, c: list[Any]) -> Any:
        """'... and near the counter': the phrases of a task whose verb and object are unsaid."""
        pps = [x for x in c if isinstance(x, PP)]
        draft = TaskD(verb="", pps=pps, start=pps[0].start, end=pps[-1].end, gap=True)
        draft.text = self.text(draft.start, draft.end)
        return self.plain([draft, *(x for x in c if not isinstance(x, PP))])

    def gap_object(self, c: list[Any]) -> Any:
        """'... and the blue one in the box': a new object with its own phrases, the verb unsaid
        (the phrases are the noun phrase's until attachment takes them out). Without a phrase
        it would only repeat a list of objects ("and the plate"), which "and" between nouns
        reads already: ``bare_gap`` makes the builder charge for it."""
        obj = c[0]
        last = obj.items[-1] if isinstance(obj, NPList) else obj
        draft = TaskD(verb="", objs=[obj], start=obj.start, end=obj.end, gap=True)
        draft.bare_gap = not last.pps
        draft.text = self.text(draft.start, draft.end)
        return self.plain([draft, *c[1:]])

    def conn(self, c: list[Token]) -> str:
        types = {t.type for t in c}
        if types & {"OR"}:
            return "or"
        if types & {"ELSE"}:
            return "else"
        if types == {"TOV"} or types == {"COMMA", "TOV"}:
            return "tov"
        return "seq"

    gapconn = conn

    def plain(self, c: list[Any]) -> Any:
        body = c[0]
        for post in c[1:]:
            body = post(body) if callable(post) else body
        return body

    def purpose(self, c: list[Any]) -> Seq:
        """'A so that C': the action, then the check that its goal holds (README of the gold)."""
        body = self.plain(c[:-2])
        return Seq([body, c[-1]], ["seq"])

    def by_means(self, c: list[Any]) -> Any:
        # "A by B-ing": B is how A is done, so B comes first; built in sentence order, so B's
        # pronouns mean A's things ("clean the table by wiping it")
        means = self.verb_task(c[1], c[2])
        return lambda body: Seq([body, means], ["seq"], last_first=True)

    def before_ing(self, c: list[Any]) -> Any:
        step = self.verb_task(c[1], c[2])  # "A before B-ing": B is the next step
        return lambda body: Seq([body, step], ["seq"])

    def _pre(self, kind: str, c: list[Any], **extra: Any) -> Control:
        cond = next(x for x in c if isinstance(x, Cond))
        body = next(x for x in c if isinstance(x, Seq))
        return Control(kind, cond, body, **extra)

    def if_pre(self, c: list[Any]) -> Control:
        return self._pre("if", c)

    def unless_pre(self, c: list[Any]) -> Control:
        ctl = self._pre("if", c)
        assert ctl.cond is not None
        ctl.cond.negated = not ctl.cond.negated
        return ctl

    def when_pre(self, c: list[Any]) -> Control | Seq:
        ctl = self._pre("when", c)
        if ctl.cond is not None and self._own_step(ctl.cond):
            # "after rinsing the cups , dry them": one of the robot's own steps is not an event
            # to wait for but the step before, in execution order
            assert ctl.cond.task is not None
            return Seq([ctl.cond.task, ctl.body], ["seq"])
        return ctl

    def _own_step(self, cond: Cond) -> bool:
        """A when-clause about one of the robot's own tasks, but not about what it perceives:
        "once you see a block" / "when you hear the bell" are waited for, not done."""
        if cond.kind != "task" or cond.task is None:
            return False
        words = self.closed.words
        return cond.task.verb not in words.sensing_verbs and not arrival_place(cond.task, words)

    def whenever_pre(self, c: list[Any]) -> Control:
        return self._pre("whenever", c)

    def until_pre(self, c: list[Any]) -> Control:
        return self._pre("until", c)

    def while_pre(self, c: list[Any]) -> Control:
        return self._pre("while", c)

    def forever_pre(self, c: list[Any]) -> Control:
        return Control("repeat", None, c[-1], times=None)

    def keep_ing(self, c: list[Any]) -> Any:
        ving = c[1]
        task = self.verb_task(ving, c[2])
        body: Any = task
        for post in c[3:]:
            body = post(body)
        return Control("repeat", None, body, times=None)

    def cease_ing(self, c: list[Any]) -> Dialogue:
        """'stop patrolling', 'quit putting blocks in the bin': cancel what does that task."""
        return Dialogue("cancel", self.plain([self.verb_task(c[1], c[2]), *c[3:]]))

    def begin_ing(self, c: list[Any]) -> Any:
        """'begin cooking the ramen': the aspect verb wraps the task it starts (gold README)."""
        return self.plain([self.verb_task(c[1], c[2]), *c[3:]])

    def await_event(self, c: list[Any]) -> Any:
        """'wait for the water to boil': wait (no argument) until the event holds (gold README).

        The tagger offers AWAIT for "for" only after "wait" with a "to" ahead, so "wait for the
        bus" stays wait_for(bus)."""
        wait = self.verb_task(c[0], TaskD(verb=""))
        event = Cond("verb", c[2], Pred("verb", self.alt(c[4]).value, args=c[5]))
        return self.plain([Control("until", event, Seq([wait], []), post=True), *c[6:]])

    def await_event_timed(self, c: list[Any]) -> Any:
        """'wait a few minutes for it to cook': the awaited event, bounded by the duration.

        The same reading as 'wait for it to cook for two minutes' (the duration as a post). The
        rule starts from the whole task (not the verb) so the grammar stays LALR: the duration is
        an ordinary post of the "wait" task, and AWAIT (tagged only after "wait" and a duration)
        decides."""
        at = next(k for k, x in enumerate(c) if isinstance(x, Token) and x.type == "AWAIT")
        event = Cond("verb", c[at + 1], Pred("verb", self.alt(c[at + 3]).value, args=c[at + 4]))
        wait = Control("until", event, Seq([c[0]], []), post=True)
        return self.plain([wait, *c[1:at], *c[at + 5 :]])

    def ensure(self, c: list[Any]) -> Cond:
        return c[1]  # type: ignore[no-any-return]

    def using_pre(self, c: list[Any]) -> Seq:
        body: Seq = c[-1]
        first: Any = body
        while isinstance(first, (Seq, Control)):  # the first clause of the body gets the instrument
            first = (
                (first.items[0] if first.items else None) if isinstance(first, Seq) else first.body
            )
        if isinstance(first, TaskD) and first.using is None:
            first.using = c[1]
        return body

    def delay_pre(self, c: list[Any]) -> Seq:
        seconds = next(x for x in c if isinstance(x, float))
        body: Seq = c[-1]
        return Seq([_wait(seconds, start_of(c[0])), body], ["seq"])

    def delay_post(self, c: list[Any]) -> Any:
        seconds = c[1]
        return lambda body: Seq([_wait(seconds, start_of(c[0])), body], ["seq"])

    def duration_post(self, c: list[Any]) -> Any:
        seconds = c[0]
        return lambda body: Control("for", None, body, seconds=seconds)

    def cond_and(self, c: list[Any]) -> Cond:
        first: Cond = c[0]
        first.also.append(Cond("be", first.subject, c[2]))
        return first

    def negated(self, c: list[Any]) -> Any:
        return _negate(c[-1])

    def permitted(self, c: list[Any]) -> Any:
        """ "you can touch the red block now": the task, marked as allowed (``may``)."""
        body = c[-1]
        for task in _tasks(body):
            task.adverbs.append("may")
        return body

    def neg(self, c: list[Any]) -> str:
        return "neg"

    # Post-modifiers return a function wrapping the task they follow.
    def times(self, c: list[Token]) -> Any:
        n = self.alt(c[0]).info
        return lambda body: Control("repeat", None, body, times=_int(n))

    def freq(self, c: list[Token]) -> Any:
        n = self.alt(c[0]).info
        return lambda body: Control("repeat", None, body, times=_int(n))

    def forever(self, c: list[Token]) -> Any:
        return lambda body: Control("repeat", None, body, times=None)

    def for_duration(self, c: list[Any]) -> Any:
        seconds = c[1]
        return lambda body: Control("for", None, body, seconds=seconds)

    def duration(self, c: list[Token]) -> float:
        n = 1.0
        unit = 1.0
        for t in c:
            a = self.alt(t)
            if t.type == "DNUM":
                n = float(a.info) if a.info is not None else 1.0
            elif t.type == "TIMEUNIT":
                unit = float(a.info)
        return n * unit

    def _post(self, kind: str, c: list[Any], negate: bool = False) -> Any:
        cond = next(x for x in c if isinstance(x, Cond))
        step = cond.task
        if kind == "when" and step is not None and self._own_step(cond):
            return lambda body: Seq([body, step], ["seq"], last_first=True)  # B-ing first
        if negate:
            cond.negated = not cond.negated
        return lambda body: Control(kind, cond, Seq([body], []), post=True)

    def until_post(self, c: list[Any]) -> Any:
        return self._post("until", c)

    def while_post(self, c: list[Any]) -> Any:
        return self._post("while", c)

    def if_post(self, c: list[Any]) -> Any:
        return self._post("if", c)

    def unless_post(self, c: list[Any]) -> Any:
        return self._post("if", c, negate=True)

    def when_post(self, c: list[Any]) -> Any:
        return self._post("when", c)

    def whenever_post(self, c: list[Any]) -> Any:
        return self._post("whenever", c)

    def adverb(self, c: list[Token]) -> Any:
        word = self.alt(c[0]).value

        def add(body: Any) -> Any:
            if isinstance(body, TaskD):
                body.adverbs.append(word)
            return body

        return add

    # ---- tasks ---------------------------------------------------------------------------------

    def task(self, c: list[Any]) -> TaskD:
        return self.verb_task(c[0], c[1])

    def args(self, c: list[Any]) -> TaskD:
        draft = TaskD(verb="")
        ends = [0]
        for x in c:
            if isinstance(x, Token):  # PART
                draft.particles.append(x.value)
                ends.append(end_of(x))  # type: ignore[arg-type]
            elif isinstance(x, list):  # objs
                draft.objs.extend(x)
                ends.extend(o.end for o in x)
            elif isinstance(x, PP):
                if x.prep == "using":
                    draft.using = x.np
                else:
                    draft.pps.append(x)
                ends.append(x.end)
        draft.end = max(ends)
        return draft

    def objs(self, c: list[Any]) -> list[Any]:
        if len(c) == 2 and _floating_quantifier(c[0], c[1]):
            # "put them all on the desk": "all" quantifies "them", not a second object; its
            # phrases belong to the pronoun (and are re-attached like any object's)
            c[0].pps.extend(c[1].pps)
            c[0].end = c[1].end
            return [c[0]]
        return list(c)

    def using(self, c: list[Any]) -> PP:
        return PP("using", c[1], start_of(c[0]), c[1].end)

    def pp(self, c: list[Any]) -> PP:
        said = self.text(start_of(c[0]), end_of(c[0]))
        goal = said in self.closed.words.goal_prepositions  # "into" is in, and a goal
        return PP(self.alt(c[0]).value, c[1], start_of(c[0]), c[1].end, goal=goal)

    def of_pp(self, c: list[Any]) -> PP:
        return PP("of", c[1], start_of(c[0]), c[1].end)


def _negate(body: Any) -> Any:
    """ "do not A": the prohibition goes to the tasks, inside what only says when or how long.

    "don't vacuum while the dog is asleep" is: while the dog is asleep, do not vacuum; "never
    open the gate for an hour" is: for an hour, do not open it; "do not touch the stove or the
    oven" prohibits each. A counted or endless repeat is negated whole (there is no tree for it:
    the parse says so rather than guess)."""
    match body:
        case TaskD():
            body.negated = not body.negated
            return body
        case (
            Control(kind="while" | "until" | "if" | "when" | "whenever", post=True)
            | Control(kind="for")
        ):
            body.body = _negate(body.body)
            return body
        case Seq(conns=conns) if all(c in ("seq", "or") for c in conns):
            body.items = [_negate(item) for item in body.items]
            return body
    return Control("not", None, body)


def _floating_quantifier(first: Any, second: Any) -> bool:
    """Whether ``second`` is "all"/"both"/"each" standing after a pronoun ("them all")."""
    return (
        isinstance(first, NP)
        and first.kind == "pronoun"
        and isinstance(second, NP)
        and second.kind == "object"
        and second.lemma in ("all", "both", "each")
    )


def _wait(seconds: float, pos: int) -> Control:
    """ "after ten minutes": wait that long first."""
    return Control("for", None, TaskD("wait", start=pos, end=pos + 1, text="wait"), seconds=seconds)


def _tasks(draft: Any) -> list[TaskD]:
    """The task drafts inside a draft (a permission applies to each)."""
    if isinstance(draft, TaskD):
        return [draft]
    if isinstance(draft, Seq):
        return [t for item in draft.items for t in _tasks(item)]
    if isinstance(draft, Control):
        return _tasks(draft.body)
    return []
