"""Reading a whole turn: its sentences unwrapped, parsed one by one, joined in order.

The parser hands a ``TurnReader`` its one-sentence parse (``ParseOne``: text and the topic for
"it" -> frame); the reader decides what to parse. A turn that is one plain sentence is parsed as
it stands. Otherwise each sentence is parsed with the topic the one before left ("Make a coffee.
Then bring it to table 6": "it" is the coffee). When a sentence does not parse as a whole, it is
tried, in turn, as

* a condition of alternatives: "If the curtain is closed or the light is on, make some water"
  (each alternative parsed with the rest, joined as one condition);
* a verb left out after "and": "put the box in the hall and the lamp in the study" (the verb
  said again: the grammar reads only phrases after a verb left out, not a whole object);
* its comma-separated clauses one by one: "It's freezing in here, please close the window".

A sentence that does not parse and tells the person's own story ("Someone got hurt", "I cut my
finger") is left out of a turn that asks for something else; any other sentence that does not
parse makes the turn fail with its error, pointing at the original words. A sentence that is
only a noun phrase is a wish when a wish marker is said with it ("A coffee, please") or when it is
an order, a thing said to be for someone ("A slice of cake for the lounge").
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

from lingua_bt import frames as F
from lingua_bt.errors import LinguaError, Unparseable
from lingua_bt.language.config import LanguageConfig
from lingua_bt.language.requests.numbers import numbered
from lingua_bt.language.requests.phrases import made
from lingua_bt.language.requests.repairs import repaired, split_repair
from lingua_bt.language.requests.rules import Unwrapped
from lingua_bt.language.requests.turns import combine, last_object, remap, sentences, text_of
from lingua_bt.language.requests.wrappers import Unwrapper
from lingua_bt.language.syntax.tokens import Token

ParseOne = Callable[[str, "F.Frame | None"], F.Frame]
TOLD = (F.Statement, F.Assertion)


def ordered(frame: F.Frame, prepositions: frozenset[str]) -> bool:
    """A noun phrase (or a choice of them) that one of its things is said to be for: an order
    ("A slice of cake for the lounge", "a tea or a juice for table 2")."""
    items = frame.items if isinstance(frame, F.SetFrame) else (frame,)
    return any(
        isinstance(i, F.ObjectFrame) and any(r.preposition in prepositions for r in i.relations)
        for i in items
    )


@dataclass
class TurnReader:
    """Reads turns with one unwrapper and configuration (see the module docstring)."""

    unwrapper: Unwrapper

    @property
    def config(self) -> LanguageConfig:
        return self.unwrapper.config

    def read(
        self,
        text: str,
        tokens: list[Token],
        topic: F.Frame | None,
        parse_one: ParseOne,
        answering: bool = False,
    ) -> F.Frame:
        u = self.unwrapper
        repair = split_repair(tokens, u.lists["self_repairs"])
        if repair is not None:  # "..., no wait, in the box": the turn as the speaker mended it
            words = self.config.words
            kinds = (frozenset(words.prepositions), frozenset(words.determiners))
            return repaired(
                *repair,
                kinds,
                lambda said, about: self.read(text_of(said), list(said), about or topic, parse_one),
            )
        tokens, renamed = numbered(tokens, u.lexicon, u.closed, self.config)
        if answering:
            answer = self._answer(tokens, topic, parse_one)
            if answer is not None:
                return answer
        parts = [u.unwrap(s) for s in sentences(tokens, self.config.requests.sentence_ends)]
        if len(parts) == 1 and not renamed and not parts[0].changed:
            try:
                frame = parse_one(text, topic)
            except LinguaError as err:
                rescued = self._repaired(parts[0], topic, parse_one)
                if rescued is None:
                    raise err from None
                return rescued
            frame = self._regapped(frame, parts[0], topic, parse_one)
            return self._wished(frame, parts[0], topic, parse_one)
        frames: list[F.Frame] = []
        stories: list[LinguaError] = []
        courtesy = next((p.courtesy for p in parts if p.courtesy), None)
        bare: list[Unwrapped | None] = []  # per frame: its sentence, when only a thing
        for part in parts:
            if part.courtesy is not None:
                continue
            try:
                frame = self.sentence(part, topic, parse_one)
            except LinguaError as err:
                if not self._story(part):
                    raise
                stories.append(err)
                continue
            if self._story(part) and self._told_as_thing(frame):
                # (an order, "a cake for the lounge", was made a request by ``_wished``)
                stories.append(Unparseable("I could not understand that sentence.", None))
                continue  # "Someone got hurt.": read as a mere noun phrase, no request
            frames.append(frame)
            bare.append(part if isinstance(frame, (F.ObjectFrame, F.SetFrame)) else None)
            topic = last_object(frame) or topic
        if stories and not frames:
            raise stories[0]
        return combine(self._ordered(frames, bare, topic, parse_one), courtesy)

    def _ordered(
        self,
        frames: list[F.Frame],
        bare: list[Unwrapped | None],
        topic: F.Frame | None,
        parse_one: ParseOne,
    ) -> list[F.Frame]:
        """ "A coffee. Bring me a cake, please.": a sentence that is only a thing, in a turn whose
        other sentences ask for something, is a thing wished for too (never left out)."""
        asks = any(p is None and not isinstance(f, TOLD) for f, p in zip(frames, bare, strict=True))
        if not asks:
            return frames
        out = []
        for frame, part in zip(frames, bare, strict=True):
            if part is not None:
                part.wish = True
                frame = self._wished(frame, part, topic, parse_one)
            out.append(frame)
        return out

    def _answer(
        self, tokens: list[Token], topic: F.Frame | None, parse_one: ParseOne
    ) -> F.Frame | None:
        """A thing said in answer to a question ("the red one please", "umm, the left one I
        guess"): its fillers and politeness dropped, never read as a wish for the thing."""
        parts = sentences(tokens, self.config.requests.sentence_ends)
        if len(parts) != 1:
            return None
        part = self.unwrapper.unwrap(parts[0])
        if part.courtesy is not None or not part.tokens:
            return None
        try:
            frame = parse_one(text_of(part.tokens), topic)
        except LinguaError:
            return None
        return frame if isinstance(frame, (F.ObjectFrame, F.SetFrame)) else None

    def sentence(self, part: Unwrapped, topic: F.Frame | None, parse_one: ParseOne) -> F.Frame:
        """One unwrapped sentence (see the module docstring); a bare thing with a wish marker
        is wanted ("A coffee for table 1, please")."""
        try:
            frame = parse_one(text_of(part.tokens), topic)
        except LinguaError as err:
            rescued = self._repaired(part, topic, parse_one)
            if rescued is None:
                raise remap(err, part.tokens) from None
            return rescued
        frame = self._regapped(frame, part, topic, parse_one)
        if isinstance(frame, TOLD) and getattr(frame, "told", True):
            # a fact told, then more after a comma: the more is usually a request ("It's
            # freezing in here, please close the window"), which the fact must not swallow
            clauses = self._clauses(part, topic, parse_one)
            if clauses is not None and any(not isinstance(c, TOLD) for c in F.walk(clauses)):
                return clauses
        return self._wished(frame, part, topic, parse_one)

    def _wished(
        self, frame: F.Frame, part: Unwrapped, topic: F.Frame | None, parse_one: ParseOne
    ) -> F.Frame:
        if isinstance(frame, (F.ObjectFrame, F.SetFrame)) and (
            part.wish or ordered(frame, self.config.requests.order_prepositions)
        ):
            wish = " ".join(self.unwrapper.wish_request)
            start = self.unwrapper.lead(part.words)  # "And a spoon, please": after the "and"
            return parse_one(f"{wish} {text_of(part.tokens[start:])}", topic)
        return frame

    def _repaired(
        self, part: Unwrapped, topic: F.Frame | None, parse_one: ParseOne
    ) -> F.Frame | None:
        return (
            self._either(part, topic, parse_one)
            or self._gapped(part, topic, parse_one)
            or self._clauses(part, topic, parse_one)
            or self._precaution(part, topic, parse_one)
        )

    def _told_as_thing(self, frame: F.Frame) -> bool:
        """A story the grammar read as a noun phrase: a verb in the past among its noun's words
        ("someone got hurt"); "A coffee." is a thing, ordered when the turn asks for more."""
        items = frame.items if isinstance(frame, F.SetFrame) else (frame,)
        words = [w for i in items if isinstance(i, F.ObjectFrame) for w in i.noun.split()]
        return any(self._past_verb(w) for w in words)

    def _past_verb(self, word: str) -> bool:
        readings = self.unwrapper.lexicon.readings(word)
        return any(r.form == "VBD" for r in readings) and not any(r.pos == "noun" for r in readings)

    def _story(self, part: Unwrapped) -> bool:
        words = part.words
        return bool(words) and words[0] in self.config.requests.story_subjects

    # --- repairs ------------------------------------------------------------------------------
    def _either(
        self, part: Unwrapped, topic: F.Frame | None, parse_one: ParseOne
    ) -> F.Frame | None:
        """ "If the curtain is closed or the light is on, make some water"."""
        words = part.words
        lead = self.unwrapper.lead(words)
        if lead >= len(words) or self.config.words.control.get(words[lead]) not in ("IF", "WHEN"):
            return None
        comma = words.index(",", lead) if "," in words[lead:] else -1
        ors = [k for k in range(lead + 1, comma) if words[k] == "or"]
        if comma < 0 or not ors:
            return None
        head, rest = part.tokens[lead], part.tokens[comma:]
        frames: list[F.If | F.When] = []
        for start, end in zip([lead + 1, *(k + 1 for k in ors)], [*ors, comma], strict=True):
            try:
                frame = parse_one(text_of([head, *part.tokens[start:end], *rest]), topic)
            except LinguaError:
                return None
            if not isinstance(frame, (F.If, F.When)):
                return None
            frames.append(frame)
        return replace(frames[0], condition=F.Selector(tuple(f.condition for f in frames)))

    def _gapped(
        self, part: Unwrapped, topic: F.Frame | None, parse_one: ParseOne
    ) -> F.Frame | None:
        """ "put the box in the hall and the lamp in the study": the verb (and its particle) said
        again after each "and"/"or" that a noun phrase follows."""
        u, words = self.unwrapper, part.words
        start = u.lead(words)
        if start >= len(words) or not u.verb_start(words[start]):
            return None
        verb = part.tokens[start : start + 1]
        particle = words[start + 1] if start + 1 < len(words) else ""
        if particle in self.config.words.particles and u.lexicon.phrasal(words[start], particle):
            verb = part.tokens[start : start + 2]
        tokens: list[Token] = []
        changed = False
        for k, tok in enumerate(part.tokens):
            tokens.append(tok)
            if k > start and tok.text in ("and", "or") and self._gap_at(words, k + 1):
                tokens.extend(made(v.text, tok) for v in verb)
                changed = True
        if not changed:
            return None
        try:
            return parse_one(text_of(tokens), topic)
        except LinguaError:
            return None

    def _regapped(
        self, frame: F.Frame, part: Unwrapped, topic: F.Frame | None, parse_one: ParseOne
    ) -> F.Frame:
        """ "Deliver the cake to the lounge and the chocolate to table 8" read as one delivery to
        a list of places, one of which is a thing with a place of its own ("the chocolate to
        table 8"): it is two deliveries, the verb left out of the second, and read so when that
        parses."""
        if not any(self._place_list_with_a_place(f) for f in F.walk(frame)):
            return frame
        return self._gapped(part, topic, parse_one) or frame

    def _precaution(
        self, part: Unwrapped, topic: F.Frame | None, parse_one: ParseOne
    ) -> F.Frame | None:
        """ "Make sure the hall light is on in case someone comes": where the grammar takes no
        precaution after the request (a goal stated), the request before it is read alone: a
        precaution says why, no state to reach. (A purpose, "so that ...", is the grammar's to
        read or refuse: it may name a state to reach.)"""
        words = part.words
        for k in range(self.unwrapper.lead(words) + 2, len(words) - 1):
            n = self.unwrapper.precaution_at(words, k)
            if n and k + n < len(words):
                try:
                    return parse_one(text_of(part.tokens[:k]), topic)
                except LinguaError:
                    return None
        return None

    def _place_list_with_a_place(self, frame: F.Frame) -> bool:
        """A place list (a task's last argument, or the object of a thing's place: "pop the
        cubes on bar 2 and the straws on the station") with a thing placed in it."""
        if isinstance(frame, F.Task) and len(frame.args) >= 2:
            places = [frame.args[-1]]
        elif isinstance(frame, F.ObjectFrame):
            places = [r.object for r in frame.relations]
        else:
            return False
        gaps = self.config.requests.gap_prepositions
        return any(
            isinstance(item, F.ObjectFrame) and any(r.preposition in gaps for r in item.relations)
            for p in places
            if isinstance(p, F.SetFrame) and p.connective == "and"
            for item in p.items[1:]
        )

    def _gap_at(self, words: list[str], i: int) -> bool:
        """Whether a clause with its verb left out starts at ``i``: a noun phrase of a few words,
        then a preposition ("... and the lamp in the study")."""
        u = self.unwrapper
        if i >= len(words) or not u.np_start(words[i]) or u.verb_start(words[i]):
            return False
        for k in range(i + 1, min(len(words), i + 5)):
            if words[k] in self.config.words.prepositions:
                return u.np_end(words[k - 1])
            if words[k] in u.breaks or words[k] in u.ends:
                return False
        return False

    def _clauses(
        self, part: Unwrapped, topic: F.Frame | None, parse_one: ParseOne
    ) -> F.Frame | None:
        """ "It's freezing in here, please close the window": clause by clause."""
        pieces: list[list[Token]] = [[]]
        for tok in part.tokens:
            if tok.text in (",", ";"):
                pieces.append([])
            else:
                pieces[-1].append(tok)
        pieces = [p for p in pieces if any(t.text[:1].isalnum() for t in p)]
        if len(pieces) < 2:
            return None
        frames = []
        for piece in pieces:
            inner = self.unwrapper.unwrap(piece)
            if inner.courtesy is not None:
                continue
            inner.wish = inner.wish or part.wish
            try:
                frame = self._wished(
                    parse_one(text_of(inner.tokens), topic), inner, topic, parse_one
                )
            except LinguaError:
                if self._story(inner):
                    continue  # "I cut my finger, could you ...": the person's own story
                return None
            frames.append(frame)
            topic = last_object(frame) or topic
        if not frames or all(isinstance(f, TOLD) for f in frames):
            return None
        try:
            return combine(frames, None)
        except LinguaError:
            return None
