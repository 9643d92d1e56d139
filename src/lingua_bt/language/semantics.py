"""Semantics: a lark Transformer, one method per grammar rule, building drafts from the parse tree.

Drafts (``drafts.py``) are close to frames but keep what later decisions need: token spans, the
prepositional phrases still unattached, unresolved pronouns. ``build.py`` turns drafts into frames
(attachment scoring, anaphora, ellipsis). Keeping this step free of those decisions means a method
here only has to say what its rule means locally.

Tokens carry their lattice position in ``start_pos``, their end in ``line`` and the index of the
chosen alternative in ``column``, so every method can find the tag's lemma and extra information.
"""

from __future__ import annotations

from typing import Any

from lark import Token, Transformer

from lingua_bt.language.conditions import ConditionRules, _end, _pos
from lingua_bt.language.drafts import (
    NP,
    PP,
    Cond,
    Control,
    Dialogue,
    NPList,
    Pred,
    QuestionD,
    Seq,
    StatementD,
    TaskD,
    span_of,
)
from lingua_bt.language.tagging import Alt, closed_class


class Semantics(ConditionRules, Transformer[Token, Any]):
    """Builds drafts; ``lattice`` and ``words`` are those of the utterance being parsed."""

    def __init__(self, lattice: list[list[Alt]], words: list[str]) -> None:
        super().__init__()
        self.lattice = lattice
        self.words = words

    def alt(self, tok: Token) -> Alt:
        return self.lattice[_pos(tok)][tok.column]  # type: ignore[index]

    def text(self, start: int, end: int) -> str:
        return " ".join(self.words[start:end])

    # ---- top level -----------------------------------------------------------------------------

    def start(self, c: list[Any]) -> Any:
        return next(x for x in c if not isinstance(x, (Token, str)) or isinstance(x, Dialogue))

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

    def statement(self, c: list[Any]) -> StatementD:
        return StatementD("is", c[0], c[2])

    def told(self, c: list[Any]) -> Cond:
        cond = Cond(
            "be", c[0], c[-1], negated=any(isinstance(t, Token) and t.type == "NOT" for t in c)
        )
        cond.told = True
        return cond

    def fragment(self, c: list[Any]) -> NP | NPList:
        return c[0]  # type: ignore[no-any-return]

    # ---- control -------------------------------------------------------------------------------

    def seq(self, c: list[Any]) -> Seq:
        items: list[Any] = []
        conns: list[str] = []
        for x in c:
            if isinstance(x, str):
                if len(items) > len(conns):
                    conns.append(x)
            else:
                items.append(x)
        return Seq(items, conns[: len(items) - 1])

    def conn(self, c: list[Token]) -> str:
        types = {t.type for t in c}
        if types & {"OR"}:
            return "or"
        if types & {"ELSE"}:
            return "else"
        if types == {"TOV"} or types == {"COMMA", "TOV"}:
            return "tov"
        return "seq"

    def plain(self, c: list[Any]) -> Any:
        body = c[0]
        for post in c[1:]:
            body = post(body) if callable(post) else body
        return body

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

    def when_pre(self, c: list[Any]) -> Control:
        return self._pre("when", c)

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
        task = self._task(ving, c[2])
        body: Any = task
        for post in c[3:]:
            body = post(body)
        return Control("repeat", None, body, times=None)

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
        return Seq([_wait(seconds, _pos(c[0])), body], ["seq"])

    def delay_post(self, c: list[Any]) -> Any:
        seconds = c[1]
        return lambda body: Seq([_wait(seconds, _pos(c[0])), body], ["seq"])

    def duration_post(self, c: list[Any]) -> Any:
        seconds = c[0]
        return lambda body: Control("for", None, body, seconds=seconds)

    def cond_and(self, c: list[Any]) -> Cond:
        first: Cond = c[0]
        first.also.append(Cond("be", first.subject, c[2]))
        return first

    def negated(self, c: list[Any]) -> Any:
        body = c[-1]
        if isinstance(body, TaskD):
            body.negated = not body.negated
            return body
        return Control("not", None, body)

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
        return self._task(c[0], c[1])

    def _task(self, verb_tok: Token, args: TaskD) -> TaskD:
        args.verb = self.alt(verb_tok).value
        args.start = _pos(verb_tok)  # type: ignore[assignment]
        args.end = max(args.end, _end(verb_tok))  # type: ignore[type-var]
        args.text = self.text(args.start, args.end)
        return args

    def args(self, c: list[Any]) -> TaskD:
        draft = TaskD(verb="")
        ends = [0]
        for x in c:
            if isinstance(x, Token):  # PART
                draft.particles.append(x.value)
                ends.append(_end(x))  # type: ignore[arg-type]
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
        return list(c)

    def using(self, c: list[Any]) -> PP:
        return PP("using", c[1], _pos(c[0]), c[1].end)

    def pp(self, c: list[Any]) -> PP:
        return PP(self.alt(c[0]).value, c[1], _pos(c[0]), c[1].end)

    def of_pp(self, c: list[Any]) -> PP:
        return PP("of", c[1], _pos(c[0]), c[1].end)

    # ---- noun phrases --------------------------------------------------------------------------

    def obj(self, c: list[Any]) -> NP | NPList:
        items = [x for x in c if isinstance(x, NP)]
        if len(items) == 1:
            return items[0]
        conns = [x for x in c if isinstance(x, str)]
        connective = "or" if "or" in conns else "and"
        start, end = items[0].start, items[-1].end
        return NPList(items, connective, start, end, self.text(start, end))

    def npconj(self, c: list[Token]) -> str:
        return "or" if any(t.type == "NPOR" for t in c) else "and"

    def np(self, c: list[Any]) -> NP:
        np: NP = c[0]
        np.core_end = np.end
        for x in c[1:]:
            if isinstance(x, PP):
                np.pps.append(x)
                np.end = max(np.end, x.end)
            elif isinstance(x, tuple):  # relative clause
                negated, pred = x
                np.rels.append((negated, pred))
                np.end = max(np.end, pred.end)
        np.text = self.text(np.start, np.end)
        return np

    def core(self, c: list[Any]) -> NP:
        det = c[0] if isinstance(c[0], dict) else None
        mods = [x for x in c if isinstance(x, Token)]
        head: NP = c[-1]
        if head.kind == "pn" and not det and not mods:
            return self._pron_noun(head)
        if head.kind == "pn":
            head.kind = "object"
        if det:
            head.det, head.card, head.number = det["det"], det["card"], det["number"]
        head.adjectives = [self._adjective(t) for t in mods] + head.adjectives
        head.start = min(
            [head.start, *(_pos(t) for t in mods), det["start"] if det else head.start]
        )
        head.text = self.text(head.start, head.end)
        return head

    def _adjective(self, tok: Token) -> str:
        if tok.type == "ADJ":
            return str(self.alt(tok).value)
        return self.words[_pos(tok)]

    def genitive(self, c: list[Any]) -> NP:
        owner: NP = c[0]
        head: NP = c[-1]
        head.adjectives = [self._adjective(t) for t in c[2:-1] if isinstance(t, Token)]
        head.possessor = owner
        head.start = owner.start
        head.det = owner.det if owner.det in ("the", "a", "an", "this", "that") else head.det
        head.text = self.text(head.start, head.end)
        return head

    def possessive(self, c: list[Any]) -> NP:
        tok: Token = c[0]
        head: NP = c[-1]
        head.adjectives = [self._adjective(t) for t in c[1:-1] if isinstance(t, Token)]
        kind = self.alt(tok).info
        word = tok.value
        if kind == "agent":
            head.possessor = NP("you", _pos(tok), _end(tok), word="you")
        elif kind == "speaker":
            head.possessor = NP("me", _pos(tok), _end(tok), word="me")
        else:
            head.possessor = NP("pronoun", _pos(tok), _end(tok), word=word)
        head.det = word
        head.start = _pos(tok)
        head.text = self.text(head.start, head.end)
        return head

    def pronoun(self, c: list[Token]) -> NP:
        t = c[0]
        return NP("pronoun", _pos(t), _end(t), word=t.value, text=self.words[_pos(t)])

    def you(self, c: list[Token]) -> NP:
        return NP("you", _pos(c[0]), _end(c[0]), word="you", text="you")

    def me(self, c: list[Token]) -> NP:
        return NP("me", _pos(c[0]), _end(c[0]), word="me", text=self.words[_pos(c[0])])

    def _pron_noun(self, head: NP) -> NP:
        word = head.lemma
        if word in ("that", "it"):
            return NP("pronoun", head.start, head.end, word=word, text=word)
        det = head.det
        np = NP(
            "object",
            head.start,
            head.end,
            nouns=[word],
            lemma=word,
            text=word,
            det=word if word in ("this", "these", "those", "all", "both", "some", "any") else None,
        )
        np.card = _DET_CARD.get(str(det))
        np.det = np.det if np.det is not None else None
        return np

    def det(self, c: list[Token]) -> dict[str, Any]:
        dets = [t for t in c if t.type in ("DET", "PN")]
        nums = [t for t in c if t.type == "NUM"]
        det = dets[0].value if dets else None
        number = _int(self.alt(nums[0]).info) if nums else None
        card = tuple(self.alt(dets[0]).info) if dets and self.alt(dets[0]).info else None
        if number is not None and (det is None or det in ("the", "these", "those", "all")):
            card = ("count" if det is None else "exact", number)
        return {"det": det, "card": card, "number": number, "start": _pos(c[0])}

    def head(self, c: list[Token]) -> NP:
        nouns = [t for t in c if t.type == "NOUN"]
        plural = any(t.type == "PLURAL_S" for t in c) or self.alt(nouns[-1]).form == "NNS"
        surface = [
            self.words[_pos(t)] if self.alt(t).length == 1 else self.alt(t).value
            for t in nouns[:-1]
        ]
        lemma = " ".join([*surface, str(self.alt(nouns[-1]).value)])
        start, end = _pos(nouns[0]), max(_end(t) for t in c)
        unknown = any(self.alt(t).unknown for t in nouns)
        return NP(
            "object",
            start,
            end,
            nouns=[str(self.alt(t).value) for t in nouns],
            lemma=lemma,
            plural=plural,
            text=self.text(start, end),
            unknown=unknown,
        )

    def head_pn(self, c: list[Token]) -> NP:
        t = c[0]
        return NP(
            "pn",
            _pos(t),
            _end(t),
            nouns=[t.value],
            lemma=t.value,
            text=t.value,
            plural=t.value.endswith("s"),
            det=self.alt(t).info,
        )

    def rel_be(self, c: list[Any]) -> tuple[bool, Pred]:
        pred: Pred = c[-1]
        return (self._negated(c), pred)

    def rel_verb(self, c: list[Any]) -> tuple[bool, Pred]:
        return (False, Pred("verb", self.alt(c[1]).value, args=c[2], end=c[2].end or _end(c[1])))

    def rel_do_not(self, c: list[Any]) -> tuple[bool, Pred]:
        return (True, Pred("verb", self.alt(c[3]).value, args=c[4], end=c[4].end or _end(c[3])))


_DET_CARD: dict[str, tuple[str, int | None]] = {
    k: tuple(v)
    for k, v in closed_class().data["determiners"].items()  # type: ignore[misc]
}
_DET_CARD.update(
    {
        "all": ("all", None),
        "any": ("any", None),
        "both": ("exact", 2),
        "this": ("exact", 1),
        "that": ("exact", 1),
        "these": ("all", None),
        "those": ("all", None),
        "one": ("exact", 1),
        "the": ("exact", 1),
    }
)


def _wait(seconds: float, pos: int) -> Control:
    """ "after ten minutes": wait that long first."""
    return Control("for", None, TaskD("wait", start=pos, end=pos + 1, text="wait"), seconds=seconds)


def _int(value: Any) -> int | None:
    try:
        n = int(float(value))
    except (TypeError, ValueError):
        return None
    return n if n >= 0 else None


__all__ = ["Semantics", "span_of"]
