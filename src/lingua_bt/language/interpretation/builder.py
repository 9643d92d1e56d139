"""Build frames from drafts: attachment choice, method names, anaphora and ellipsis, control.

Drafts are read in sentence order; which earlier object a pronoun means is ``anaphora.py``'s
(the same clause's own objects are not candidates; with no antecedent the ParseContext topic is
used, else the anaphora stays unresolved). A missing object (ellipsis, "take the cup and place in
the sink") is the previous clause's object. The parser compares whole parses, so the builder also
charges a ``penalty`` for readings that build implausible tasks: a destination verb with no
destination ("put the cans" + "bottles in the bin" instead of "put the cans and bottles in the
bin"), or a bare clause of a word that is a noun as much as a verb ("throw away beer and coke").

Penalties and word classes come from the configuration (``costs``, ``words``) the parser gives.
``choices`` selects an attachment candidate per clause (by clause start position); absent means the
best by default score. The parser varies it when an AttachmentScorer is given.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from lingua_bt import frames as F
from lingua_bt.language.config import LanguageConfig, Words
from lingua_bt.language.interpretation.anaphora import (
    Mention,
    both,
    resolve,
    resolved,
    share_objects,
)
from lingua_bt.language.interpretation.attachment import VERB, Attachment, candidates, flatten
from lingua_bt.language.interpretation.properties import (
    negative_quantifier,
    pred_end,
    state_property,
)
from lingua_bt.language.lexicon.closed_class import ClosedClass
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.semantics.conditions import arrival_place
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

_DIALOGUE = {
    "affirmative": F.Affirmative,
    "negative": F.Negative,
    "terminal": F.Terminal,
    "cancel": F.Cancel,
}


@dataclass
class Builder:
    """Builds the frames of one reading of one utterance (see the module docstring)."""

    lexicon: Lexicon
    closed: ClosedClass
    config: LanguageConfig
    words: list[str]
    topic: F.Frame | None = None
    choices: dict[int, int] = field(default_factory=dict)
    options: dict[int, list[Attachment]] = field(default_factory=dict)
    mentions: list[Mention] = field(default_factory=list)
    clause: int = -1
    verb: str = ""  # the verb of the clause being built (pronouns read it)
    root: Any = None
    penalty: float = 0.0  # implausible choices the parse forced (compared across parses)
    loose: dict[int, str] = field(default_factory=dict)  # skipped modifiers by position
    given: set[int] = field(default_factory=set)  # ... the positions already given to a task

    # ---- entry ---------------------------------------------------------------------------------

    def build(self, draft: Any) -> F.Frame:
        """The frame of a draft; a draft of an unknown type is a programming error."""
        if self.root is None:
            self.root = draft
        match draft:
            case Seq():
                return self.seq(draft)
            case TaskD():
                return self.task(draft)
            case Control():
                return self.control(draft)
            case Cond():
                return self.cond(draft)
            case NP() | NPList():
                return self.obj(draft)
            case Dialogue(kind="cancel", body=body) if body is not None:
                return F.Cancel(self.build(body))
            case Dialogue(kind=kind):
                return _DIALOGUE[kind]()
            case QuestionD(kind="forget", body=Seq() as body):
                return F.Forget(self.seq(body))
            case ForgetD(what=what):
                return F.Forget(None, what)
            case RedoD(times=times):
                return F.Redo(times)
            case CorrectionD(kind=kind, body=body, says_no=says_no):
                step = self.seq(body) if body is not None else None
                return F.Correction(kind, step, says_no)
            case QuestionD(kind=kind, body=body, text=text):
                return F.Question(kind, self.seq(body) if body is not None else None, text)
            case StatementD(name=name, subject=subject, obj=obj):
                args = (self.statement_arg(subject), self.statement_arg(obj))
                return F.Statement(name, args, " ".join(self.words))
        raise TypeError(f"no frame for draft {draft!r}")

    # ---- control -------------------------------------------------------------------------------

    def seq(self, s: Seq) -> F.Frame:
        share_objects(s, self.words, self.lexicon, self.closed)
        groups: list[list[F.Frame]] = [[]]
        for k, item in enumerate(s.items):
            if k and s.conns[k - 1] in ("seq", "tov"):
                groups.append([])
            if isinstance(item, SceneD):  # "there is coffee in the pot": mentioned, not done
                self.mentions.append(Mention(self.obj(item.obj), item.obj.start, True))
                continue
            groups[-1].append(self.build(item))
        parts = [g[0] if len(g) == 1 else F.Selector(tuple(g)) for g in groups if g]
        if s.last_first and len(parts) > 1:
            parts.insert(0, parts.pop())
        if len(parts) == 1:
            return parts[0]
        flat: list[F.Frame] = []
        for p in parts:
            flat.extend(p.children if isinstance(p, F.Sequence) else (p,))
        return F.Sequence(tuple(flat))

    def control(self, c: Control) -> F.Frame:
        match c.kind:
            case "repeat":
                return F.Repeat(c.times, self.build(c.body))
            case "for":
                return F.ForDuration(float(c.seconds or 0.0), self.build(c.body))
            case "not":
                return F.Not(self.build(c.body))
        assert c.cond is not None
        if c.post:  # body first: its objects are mentioned before the condition's
            body = self.build(c.body)
            cond = self.cond(c.cond)
        else:
            cond = self.cond(c.cond)
            if c.kind == "if" and isinstance(c.body, Seq) and "else" in c.body.conns:
                k = c.body.conns.index("else")
                then = self.seq(Seq(c.body.items[: k + 1], c.body.conns[:k]))
                other = self.seq(Seq(c.body.items[k + 1 :], c.body.conns[k + 1 :]))
                return F.If(cond, then, other)
            body = self.build(c.body)
        match c.kind:
            case "if":
                return F.If(cond, body, None)
            case "when" | "whenever":
                return F.When(cond, body, persistent=c.kind == "whenever")
            case "until":
                return F.Until(cond, body)
            case "while":
                return F.While(cond, body)
        raise ValueError(f"no frame for control {c.kind!r}")

    def cond(self, c: Cond) -> F.Frame:
        if c.also:
            first = self.cond(Cond(c.kind, c.subject, c.pred, c.negated, c.task, c.told, c.goal))
            shared = first.subject if isinstance(first, F.Assertion) else None
            rest = []
            for more in c.also:
                frame = self.cond(more)
                if isinstance(frame, F.Assertion) and shared is not None:
                    frame = F.Assertion(
                        shared, frame.property, frame.negated, frame.told, goal=frame.goal
                    )
                rest.append(frame)
            return F.Sequence((first, *rest))
        if c.kind == "task" and c.task is not None:
            place = arrival_place(c.task, self.config.words)
            if place is not None:  # "once you reach the office": the robot comes to be there
                said = [c.task.verb, *c.task.particles, *(p.prep for p in c.task.pps)]
                at = {"preposition": "at", "object": self.obj(place), "arrival": " ".join(said)}
                return F.Assertion(F.Agent(), at, negated=c.negated, event=True)
            task = self.task(c.task)
            return F.Not(task) if c.negated else task
        self.clause = -2 - (c.subject.start if c.subject is not None else 0)
        if isinstance(c.subject, NP) and c.subject.kind == "pronoun" and pred_state(c.pred):
            subject: F.Frame = self.anaphora(c.subject.word, pred_state(c.pred))
        else:
            subject = self.obj(c.subject) if c.subject is not None else self.anaphora("it")
        subject, negate, none = negative_quantifier(subject, self.config.words, subject=True)
        negated = c.negated != negate  # "if there is none": none of it is, so it is not
        if c.subject is not None:  # "no bread" names a kind for "some", nothing for "it"
            self.mentions.append(Mention(subject, self.clause, True, kind=none))
        pred = c.pred
        prop: dict[str, Any]
        event = False
        if c.kind == "there":
            rel = (
                subject.relations[0]
                if isinstance(subject, F.ObjectFrame) and subject.relations
                else None
            )
            if rel is not None:
                assert isinstance(subject, F.ObjectFrame)
                subject = F.ObjectFrame(**{**subject.__dict__, "relations": subject.relations[1:]})
                prop = {"preposition": rel.preposition, "object": rel.object}
            else:
                prop = {"adjective": "existing"}  # "there is X": X exists
        else:
            prop = state_property(pred, self.lexicon, self.obj)
            # "the bell rings", "a block appears": phrased as a change, not a state
            event = pred.kind == "verb" and not (pred.args is not None and pred.args.objs)
            if isinstance(prop.get("object"), F.Frame):  # "if the cup has no lid"
                prop["object"], negate, _ = negative_quantifier(
                    prop["object"], self.config.words, subject=False
                )
                negated = negated != negate
        start = c.subject.start if c.subject is not None else pred_end(pred)
        adverbs = self._loose_within(start, pred_end(pred))
        if adverbs:
            prop["adverbs"] = adverbs
        if isinstance(prop.get("object"), F.Frame):  # "if the gate is open , lock it"
            self.mentions.append(Mention(prop["object"], self.clause, False, pred.value))
        items = resolved(subject) if isinstance(subject, F.Anaphora) else subject
        if isinstance(items, F.SetFrame):  # "the cup and the bowl are empty": each of them
            each = [
                F.Anaphora(subject.word, i) if isinstance(subject, F.Anaphora) else i
                for i in items.items
            ]
            checks = tuple(F.Assertion(i, prop, negated, c.told, event, c.goal) for i in each)
            return F.Selector(checks) if items.connective == "or" else F.Sequence(checks)
        return F.Assertion(subject, prop, negated=negated, told=c.told, event=event, goal=c.goal)

    # ---- tasks ---------------------------------------------------------------------------------

    def task(self, t: TaskD) -> F.Frame:
        costs, classes = self.config.costs, self.config.words
        if t.gap or t.bare_gap:
            # a verbless clause with no task before it to repeat, or one of an object alone
            self.penalty += costs.gap
        chain = flatten(t)
        options = candidates(t, chain, self.lexicon, self.config)
        self.options[t.start] = options
        chosen = options[min(self.choices.get(t.start, 0), len(options) - 1)]
        for j, target in enumerate(chosen.targets):
            if target != VERB:
                anchor = chain.anchors[target]
                assert anchor is not None
                last = anchor.items[-1] if isinstance(anchor, NPList) else anchor
                last.pps.append(chain.pps[j])
        verb_pps = [chain.pps[j] for j, target in enumerate(chosen.targets) if target == VERB]
        if any(_placed_list(pp, classes) for pp in verb_pps):
            # "put the cup on the shelf and the plate in the sink": a place whose last item has
            # a place of its own is rather a second task, its verb unsaid (gapping)
            self.penalty += costs.placed_list_item
        if t.using is not None:
            verb_pps.append(PP("with", t.using, t.end, t.end))
        previous = [m for m in self.mentions if m.direct and m.clause != t.start]
        self.clause = t.start
        self.verb = t.verb
        if previous and _particle_is_destination(t, classes):
            # "take pot, fill it, put on burner": after an object was named, a destination verb's
            # "on"/"in" starts a destination (the object unsaid), not a phrasal verb "put on"
            self.penalty += costs.particle_as_destination
        if len(t.particles) > 1 and t.objs:
            # "turn back right burner on": one phrasal verb has one particle; a word before the
            # object that could be its adjective ("back") rather is
            self.penalty += costs.split_particles
        if len(t.objs) > 1 and isinstance(t.objs[0], NP) and t.objs[0].kind == "object":
            # "give me the cup" is usual; "give the dog a bone" is rarer
            self.penalty += costs.object_before_recipient
        args: list[F.Frame] = [self.obj(o) for o in t.objs]
        role = ""
        if len(args) == 2 and self._recipient(t.verb, args[0]):
            # "bring me the cup" is "bring the cup to me", "get me a towel" is "get a towel for
            # me": one order, the thing first and the recipient marked by its preposition
            role = self._recipient_role(t.verb)
            args.reverse()
            self.mentions.append(Mention(args[0], t.start, True, verb=t.verb))
            self.mentions.append(Mention(args[1], t.start, False, role))
        else:
            if len(args) == 2:  # two things side by side, neither a recipient: a misreading
                self.penalty += costs.double_object
            for frame in args:
                self.mentions.append(Mention(frame, t.start, True, verb=t.verb))
        prepositional = bool(verb_pps) and verb_pps[0].prep == "of"  # "dispose of X" has no object
        if not t.objs and not prepositional and self._elliptic(t, bool(previous)):
            antecedent = resolved(previous[-1].frame) if previous else self.topic
            args.insert(0, F.Anaphora("", antecedent))
        for pp in verb_pps:
            frame = self.obj(pp.np)
            args.append(frame)
            self.mentions.append(Mention(frame, t.start, False, pp.prep, verb=t.verb))
        if t.verb in classes.goal_verbs and not t.particles and not verb_pps and t.objs:
            self.penalty += costs.goal_missing  # "put the cans, bottles and chip bag in ..."
        if not args and not t.particles and self._noun_too(t):
            # "throw away the beer and coke": a bare clause of a word that is also a noun is
            # rather one more item of the list before it (instructions hardly end on "and coke"
            # meaning "and turn into coke"); "wait" and other plain intransitives are verbs first
            self.penalty += costs.bare_noun_verb
        preps = [role] * bool(role) + [_canon(pp.prep) for pp in verb_pps]
        name = "_".join([t.verb, *t.particles, *preps]).replace(" ", "_")
        particle = "_".join(t.particles) or None
        adverbs = (*self._modifiers(t), *t.adverbs)
        return self._refusals(
            F.Task(name, t.verb, particle, tuple(args), t.negated, t.text, adverbs)
        )

    def _refusals(self, task: F.Task) -> F.Frame:
        """A thing of a task said with a negative quantifier: "bring no coffee to table 2",
        "put nothing in the box" is the task not to be done with any such thing. "bring coffee
        to table 2 but no cake": an exception from one thing (not from all of a kind) is a
        contrast, the same task not to be done with the thing excepted."""
        args, text, refused = [], task.text, False
        for arg in task.args:
            anything, negate = self._any(arg)
            if negate and isinstance(arg, F.ObjectFrame) and isinstance(anything, F.ObjectFrame):
                text = text.replace(arg.text, anything.text, 1)
            refused = refused or negate
            args.append(anything)
        task = replace(task, args=tuple(args), negated=task.negated or refused, text=text)
        first = task.args[0] if task.args else None
        if not isinstance(first, F.ObjectFrame) or first.cardinality.kind == "all":
            return task
        refusals = [
            replace(task, args=(anything, *task.args[1:]), negated=True, text="")
            for r in first.relations
            if r.preposition == "except"
            for anything, negate in [self._any(r.object)]
            if negate
        ]
        return F.Sequence((task, *refusals)) if refusals else task  # the "but" is the exception's

    def _any(self, thing: F.Frame) -> tuple[F.Frame, bool]:
        """A thing said with a negative quantifier as any such thing ("no more coffee": any
        more coffee, "nothing": anything), and whether it was; others as they are."""
        words = self.config.words
        if isinstance(thing, F.ObjectFrame) and thing.text in words.duration_bounds:
            return thing, False  # "no more than" is a bound ("set it to no more than 3 minutes")
        described, negate, _ = negative_quantifier(thing, words, subject=False)
        if negate and isinstance(described, F.ObjectFrame) and described.text:
            said = described.text
            head = "none" if said.startswith("none") else "no"  # none -> any, nothing -> anything
            described = replace(described, text="any" + said[len(head) :])
        return described, negate

    def _loose_within(self, start: int, end: int) -> list[str]:
        """The skipped modifiers inside a condition ("... face directly away from the tv")."""
        taken = sorted(p for p in self.loose if start <= p < end and p not in self.given)
        self.given.update(taken)
        return [self.loose[p] for p in taken]

    def _modifiers(self, t: TaskD) -> list[str]:
        """The skipped modifiers standing before the end of this clause, or after it before the
        next clause starts, and not yet given to an earlier one ("also , bring the salt", "fill
        it halfway with water", "take the tray inside"), in order."""
        breaks = self.config.words.break_words
        taken = sorted(
            pos
            for pos in self.loose
            if pos not in self.given
            and (pos < t.end or not any(w in breaks for w in self.words[t.end : pos]))
        )
        self.given.update(taken)
        return [self.loose[pos] for pos in taken]

    def _recipient(self, verb: str, first: F.Frame) -> bool:
        """Whether the first of two objects is a recipient: a person ("me", "us", "you", "them"),
        or anything after a verb that gives (WordNet's double-object frames, "give the dog a
        bone")."""
        if isinstance(first, (F.Speaker, F.Agent, F.Anaphora)):
            return True
        info = self.lexicon.verb(verb)
        gives = info is not None and bool(info.frames & {14, 15})
        return gives or verb in self.config.words.recipient_to_verbs

    def _recipient_role(self, verb: str) -> str:
        """ "to" for a verb that gives something to someone (WordNet's frame "Somebody ----s
        something to somebody", or ``recipient_to_verbs``), else "for" (one that gets, makes
        or prepares something for someone)."""
        info = self.lexicon.verb(verb)
        gives = info is not None and 15 in info.frames
        return "to" if gives or verb in self.config.words.recipient_to_verbs else "for"

    def _noun_too(self, t: TaskD) -> bool:
        """Whether the clause's verb word has a noun reading not far below its verb one."""
        readings = self.lexicon.readings(self.words[t.start]) if t.start < len(self.words) else ()
        nouns = [r.weight for r in readings if r.pos == "noun"]
        verbs = [r.weight for r in readings if r.pos == "verb"]
        margin = self.config.costs.noun_verb_margin  # "waste", "sink" are nouns too; "wait" hardly
        return bool(nouns and verbs) and max(nouns) >= max(verbs) - margin

    def _elliptic(self, t: TaskD, has_antecedent: bool) -> bool:
        """Whether a clause without an object leaves its object unsaid (not intransitive)."""
        classes = self.config.words
        if t.verb in classes.motion_verbs or t.verb in classes.sensing_verbs:
            return False
        info = self.lexicon.verb(t.verb)
        if info is None or not info.transitive:
            return False
        if t.verb in classes.pp_verbs or t.particles or t.using is not None:
            return True
        return has_antecedent and not info.agent_intransitive

    # ---- objects -------------------------------------------------------------------------------

    def statement_arg(self, x: NP | NPList) -> F.Frame:
        if isinstance(x, NP) and x.kind == "pronoun":
            return F.ObjectFrame(noun=x.word, determiner=x.word, text=x.word)
        return self.obj(x)

    def obj(self, x: NP | NPList) -> F.Frame:
        match x:
            case NPList(items=items, connective=connective):
                frames: list[F.Frame] = []
                for item in items:  # "the big box and the small one": one box
                    frame = self.obj(item)
                    frames.append(_one_of(frame, frames[-1] if frames else None))
                return F.SetFrame(tuple(frames), connective)
            case NP(kind="you"):
                return F.Agent()
            case NP(kind="me"):
                return F.Speaker()
            case NP(kind="pronoun", word=word):
                return self.anaphora(word)
        bare = x.det == x.lemma and not (x.adjectives or x.pps or x.rels or x.nouns[:-1])
        partitive = x.lemma in self.config.words.partitives
        if bare and partitive and any(m.clause != self.clause for m in self.mentions):
            # "fetch the sorbet and scoop some onto a plate", "if you find any": a bare
            # quantifier leaves its noun unsaid; like a pronoun it names an earlier object
            return self.anaphora(x.lemma)
        pair = both(self.mentions, self.clause) if bare and x.lemma == "both" else None
        if pair is not None:
            return F.Anaphora("both", pair)
        earlier = [m.frame for m in self.mentions if m.direct and m.clause != self.clause]
        return _one_of(self.object_frame(x), earlier[-1] if earlier else None)

    def _related(self, pp: PP, x: NP) -> F.Frame:
        """The object of a phrase describing ``x``; in an exception a described "one" is one of
        the things excepted from ("all the cups but the green one": a green cup)."""
        frame = self.obj(pp.np)
        if _canon(pp.prep) == "except":
            return _one_of(frame, F.ObjectFrame(x.lemma))
        return frame

    def object_frame(self, x: NP) -> F.Frame:
        classes = self.config.words
        pps = list(x.pps)
        amount: str | None = None
        if pps and pps[0].prep == "of" and isinstance(pps[0].np, NP) and pps[0].np.kind == "object":
            inner = pps[0].np
            head = x.lemma.split(" ")[-1]
            if head in classes.amount_words or (
                x.nouns[-1:] and x.nouns[-1] in classes.amount_words
            ):
                amount = " ".join(
                    w for w in [str(x.number) if x.number is not None else "", x.lemma] if w
                )
                inner.pps.extend(pps[1:])
                inner.adjectives = x.adjectives + inner.adjectives
                if inner.det is None and x.det in ("the", "a", "an", "this", "that", "some", "any"):
                    inner.det = x.det
                if inner.card is None:
                    inner.card = _card(x)  # "the bag of chips" is one (bag of) chips
                    inner.plural = False
                frame = self.object_frame(inner)
                assert isinstance(frame, F.ObjectFrame)
                return F.ObjectFrame(
                    **{**frame.__dict__, "amount": amount, "text": x.text or frame.text}
                )
            if x.lemma in classes.quantifier_words and not x.adjectives:
                inner.pps.extend(pps[1:])
                inner.det = x.lemma  # "the rest of the chips": determiner "rest", all of them
                inner.card = _card(x) if x.lemma not in ("one",) else ("exact", 1)
                if x.lemma in ("all", "both", "each", "every", "rest"):
                    inner.card = ("all", None) if x.lemma != "both" else ("exact", 2)
                frame = self.object_frame(inner)
                assert isinstance(frame, F.ObjectFrame)
                return F.ObjectFrame(**{**frame.__dict__, "text": x.text or frame.text})
        relations = [F.Relation(_canon(pp.prep), self._related(pp, x)) for pp in pps]
        if x.possessor is not None:
            relations.insert(0, F.Relation("of", self.obj(x.possessor)))
        adjectives = list(x.adjectives)
        negated: list[str] = []
        for neg, pred in x.rels:
            # a relative clause says what an assertion would: "that is red", "that comes to
            # waste", "that holds water"; its state is an adjective or a relation of the thing
            prop = state_property(pred, self.lexicon, self.obj)
            if "preposition" in prop:
                name = ("not_" if neg else "") + prop["preposition"]
                relations.append(F.Relation(name, prop["object"]))
            else:
                (negated if neg else adjectives).append(prop["adjective"])
        kind, n = _card(x)
        core_end = x.core_end if x.core_end >= 0 else x.end
        end = max([core_end, *(p.end for p in pps)])
        text = " ".join(self.words[x.start : end]) if end > x.start else x.text
        return F.ObjectFrame(
            noun=x.lemma,
            adjectives=tuple(adjectives),
            determiner=x.det,
            cardinality=F.Cardinality(kind, n),
            relations=tuple(relations),
            negated_adjectives=tuple(negated),
            text=text,
            amount=amount,
            label=x.label,
        )

    def anaphora(self, word: str, state: str = "") -> F.Anaphora:
        words = self.config.words
        return resolve(word, self.mentions, self.clause, self.verb, self.topic, words, state)


def pred_state(pred: Pred) -> str:
    """The adjective a predicate says ("it is full": "full"), else ""."""
    return pred.value if pred.kind == "adjective" else ""


def _one_of(frame: F.Frame, before: F.Frame | None) -> F.Frame:
    """ "the blue one" after "the red block": a blue block, the noun of the object before.

    Only a described "one" ("the blue one", "a bigger one", "another one") stands for a noun;
    the object before is the nearest direct object of an earlier clause or the item before in a
    list.
    Like a pronoun, the word is kept: an anaphora "one" resolved to the described thing."""
    antecedent = resolved(before) if before is not None else None
    if not (
        isinstance(frame, F.ObjectFrame)
        and frame.noun in ("one", "ones")
        and (frame.adjectives or frame.determiner == "another")
        and isinstance(antecedent, F.ObjectFrame)
        and antecedent.noun not in ("one", "ones")
    ):
        return frame
    return F.Anaphora(frame.noun, replace(frame, noun=antecedent.noun))


def _placed_list(pp: PP, classes: Words) -> bool:
    """A verb's place that is a list whose last item has a place phrase of its own."""
    if not isinstance(pp.np, NPList):
        return False
    last = pp.np.items[-1]
    return any(inner.prep in classes.directional_prepositions for inner in last.pps)


def _particle_is_destination(t: TaskD, classes: Words) -> bool:
    """A destination verb read as verb + particle + object, the particle also a preposition."""
    return (
        len(t.particles) == 1
        and not t.pps
        and len(t.objs) == 1
        and t.verb in classes.pp_verbs
        and t.verb not in classes.complete_object_verbs  # "turn on the tv" is phrasal
        and t.particles[0] in classes.prepositions
        and t.particles[0] in classes.directional_prepositions
    )


def _card(x: NP) -> tuple[str, int | None]:
    first = x.det.split()[0] if x.det else None  # "the other chairs": as "the chairs"
    if x.card is not None:
        kind, n = x.card
        if first == "the" and x.plural and x.number is None:
            return ("all", None)
        return (kind, n)
    if first in ("the", "this", "that") and x.plural:
        return ("all", None)
    return ("all", None) if x.plural else ("exact", 1)


def _canon(prep: str) -> str:
    return prep.replace(" ", "_")
