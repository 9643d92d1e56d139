"""Wishes and goals in a request's words: what the person wants to have, or to be so.

==========================================  ==================================================
said                                        read as
==========================================  ==================================================
"I'd like a coffee at table 4"              "bring me a coffee at table 4"
"I'd like the curtains closed"              "make sure the curtains is closed"
"I'd like it delivered to table 2"          "deliver it to table 2"
"Keep the curtains closed"                  "make sure the curtains is closed"
"Table 2 needs a straw"                     "bring a straw to table 2"
"The yoghurt should be on table 2"          "make sure the yoghurt is on table 2"
"The tray should go to bar 2"               "bring the tray to bar 2"
"Ensure A is X and B is Y"                  "ensure A is X and ensure B is Y"
"No need to bring a straw, just the milk"   "do not bring a straw , bring the milk"
"I'm sitting at table 3"                    "I am at table 3"
==========================================  ==================================================
"""

from __future__ import annotations

from lingua_bt.language.requests.phrases import made
from lingua_bt.language.requests.rules import Rules, Unwrapped
from lingua_bt.language.syntax.tokens import Token


class Wishes(Rules):
    """The rules of the module docstring."""

    def state_kept(self, out: Unwrapped, i: int) -> bool:
        """ "keep the curtains closed" -> "make sure the curtains is closed"."""
        words = [t.text for t in out.tokens]
        if words[i] not in self.config.requests.state_verbs:
            return False
        end = self.clause_end(words, i + 1)
        if end - (i + 1) < 2 or not self.is_state(words[end - 1]):
            return False
        if not self.np_start(words[i + 1]) or not self.np_end(words[end - 2]):
            return False
        out.tokens[i:end] = self.ensure(out.tokens[i + 1 : end - 1], out.tokens[end - 1])
        return True

    def made_state(self, out: Unwrapped, i: int) -> bool:
        """ "make it a bit warmer in here" -> "make sure it is warmer": "make" an "it" of the
        weather some state (the place after it adds nothing)."""
        words = out.words
        if words[i : i + 2] != ["make", "it"]:
            return False
        k = i + 2
        k += self.lists["intensifiers"].at(words, k)
        if k >= len(words) or not any(r.pos == "adj" for r in self.lexicon.readings(words[k])):
            return False
        end = self.clause_end(words, k + 1)
        if k + 1 < end and words[k + 1] not in self.config.words.prepositions:
            return False  # "make it ready for table 2" is about what it is for
        out.tokens[i:end] = self.ensure(out.tokens[i + 1 : i + 2], out.tokens[k])
        return True

    def location(self, out: Unwrapped, i: int) -> bool:
        """ "I'm sitting at table 3" -> "I am at table 3"."""
        words = [t.text for t in out.tokens]
        if words[i : i + 2] not in (["i", "am"], ["we", "are"]) or len(words) < i + 4:
            return False
        if words[i + 2] not in self.config.requests.location_verbs:
            return False
        if words[i + 3] not in self.config.words.prepositions:
            return False
        del out.tokens[i + 2]
        return True

    def wish(self, out: Unwrapped) -> None:
        words = [t.text for t in out.tokens]
        start = self.lead(words)
        n = self.lists["wish_prefixes"].at(words, start)
        longer = max(
            self.lists[name].at(words, start)
            for name in ("request_prefixes", "gerund_prefixes", "negating_prefixes")
        )
        if n == 0 or longer >= n or start + n >= len(words):
            return
        anchor = out.tokens[start]
        rest = out.tokens[start + n :]
        if rest[0].text == "to" and len(rest) > 2:  # "I'd like to order a coffee"
            rest = rest[2:]
        end = len(rest)
        while end and rest[end - 1].text in self.ends:
            end -= 1
        body, marks = rest[:end], rest[end:]
        out.tokens[start:] = [*self.wanted(body, anchor), *marks]
        out.request = out.changed = True

    def wanted(self, body: list[Token], anchor: Token) -> list[Token]:
        """What a wish asks: each conjunct a state, a participle's action, or a thing."""
        parts = _split_and(body)
        states = [self.as_state(p) for p in parts]
        if len(parts) > 1 and not any(states):
            states = [None]
            parts = [body]
        out: list[Token] = []
        for k, (part, state) in enumerate(zip(parts, states, strict=True)):
            if k:
                out.append(made("and", part[0]))
            if state is not None:
                out.extend(state)
                continue
            action = self.as_participle(part)
            out.extend(
                action
                if action is not None
                else [*(made(w, anchor) for w in self.wish_request), *part]
            )
        return out

    def as_state(self, part: list[Token]) -> list[Token] | None:
        words = [t.text for t in part]
        if len(words) < 2 or not self.is_state(words[-1]) or not self.np_start(words[0]):
            return None
        if not self.np_end(words[-2]):  # "an orange": the word is the thing, no state of it
            return None
        return self.ensure(part[:-1], part[-1])

    def as_participle(self, part: list[Token]) -> list[Token] | None:
        """ "the lunch box delivered to the merch zone" -> "deliver the lunch box to ..."."""
        for k in range(1, len(part)):
            word = part[k].text
            readings = self.lexicon.readings(word)
            if any(r.pos == "verb" and r.form == "VBN" for r in readings) and not any(
                r.pos == "noun" for r in readings
            ):
                lemma = next(r.lemma for r in readings if r.pos == "verb" and r.form == "VBN")
                if k + 1 < len(part) and part[k + 1].text in self.config.words.prepositions:
                    return [made(lemma, part[k]), *part[:k], *part[k + 1 :]]
        return None

    def modal(self, out: Unwrapped) -> None:
        """ "The yoghurt should be on table 2", "the tray should go to bar 2", "table 2 needs a
        straw": a thing or place that ought to be or have something, at the sentence's start."""
        words = out.words
        start = self.lead(words)
        if start + 1 >= len(words) or not self.subject_start(words, start):
            return
        for k in range(start + 1, min(len(words), start + 8)):
            if words[k] in self.breaks or words[k] in self.ends:
                return
            for name in ("modal_states", "modal_moves", "needs"):
                n = self.lists[name].at(words, k)
                if n == 0 or k + n >= len(words) or not self.np_end(words[k - 1]):
                    continue
                if words[k - 1] in self.config.words.control:  # "... whoever needs it"
                    continue
                subject, rest = out.tokens[start:k], out.tokens[k + n :]
                anchor = out.tokens[k]
                if name == "modal_states":
                    new = [
                        *(made(w, anchor) for w in self.state_request),
                        *subject,
                        made("is", anchor),
                        *rest,
                    ]
                elif name == "modal_moves":
                    if rest[0].text not in self.config.words.prepositions:
                        continue
                    new = [made(self.wish_request[0], anchor), *subject, *rest]
                else:
                    end = self.clause_end([t.text for t in rest], 0)
                    new = [
                        made(self.wish_request[0], anchor),
                        *rest[:end],
                        made("to", anchor),
                        *subject,
                        *rest[end:],
                    ]
                out.tokens[start:] = new
                out.request = out.changed = True
                return

    def subject_start(self, words: list[str], i: int) -> bool:
        """Whether a sentence starts with a noun phrase as its subject, not an instruction: a
        determiner or possessive ("the lounge needs ...") or a numbered name ("table 2 ...");
        never "I"/"you" (wishes and requests of their own)."""
        w = self.config.words
        if words[i] in w.determiners or words[i] in w.possessives:
            return True
        numbered = i + 1 < len(words) and (words[i + 1][:1].isdigit() or words[i + 1] in w.numbers)
        return numbered and any(r.pos == "noun" for r in self.lexicon.readings(words[i]))

    def ensure_each(self, out: Unwrapped) -> None:
        """ "Make sure A is X and B is Y": the second condition gets its own "make sure"."""
        words = out.words
        ensure = self.lists["ensure_phrases"]
        first = next((k for k in range(len(words)) if ensure.at(words, k)), None)
        if first is None:
            return
        copulas = {*self.config.requests.copulas, "has", "have", "had"}  # "has been swept"
        k = len(words) - 1
        while k > first:
            if not any(w in copulas for w in words[first:k]):
                break  # "make sure the xbox and the tv are connected": one condition
            if words[k] == "and" and k + 1 < len(words) and self.np_start(words[k + 1]):
                end = self.clause_end(words, k + 1)
                if any(w in copulas for w in words[k + 2 : end]) and not ensure.at(words, k + 1):
                    anchor = out.tokens[k + 1]
                    phrase = self.config.requests.ensure_phrases[0]
                    out.tokens[k + 1 : k + 1] = [made(w, anchor) for w in phrase.split()]
                    out.changed = True
            k -= 1

    def there_is(self, out: Unwrapped) -> None:
        """ "Ensure there's coffee ready": the thing is the subject of the state ("ensure coffee
        is ready")."""
        words = out.words
        ensure = self.lists["ensure_phrases"]
        for k in range(len(words)):
            n = ensure.at(words, k)
            there = k + n
            if not n or words[there : there + 1] != ["there"]:
                continue
            if words[there + 1 : there + 2] not in (["is"], ["are"]):
                continue
            end = self.clause_end(words, there + 2)
            end = next((j for j in range(there + 2, end) if self.precaution_at(words, j)), end)
            while end and words[end - 1] in (*self.ends, ","):
                end -= 1
            if end - there < 4 or not self.is_state(words[end - 1]):
                return
            copula = out.tokens[there + 1]
            subject = out.tokens[there + 2 : end - 1]
            out.tokens[there:end] = [*subject, copula, out.tokens[end - 1]]
            out.changed = True
            return

    def contrast(self, out: Unwrapped) -> None:
        """ "No need to bring a straw, just the milk drink": the thing after "just" is wanted,
        by the verb the negation was about."""
        words = out.words
        negations = ("no need to", *self.config.requests.negating_prefixes, "do not", "never")
        start = self.lead(words)
        n = max(
            (
                len(p.split())
                for p in negations
                if words[start : start + len(p.split())] == p.split()
            ),
            default=0,
        )
        if n == 0 or start + n >= len(words):
            return
        verb = out.tokens[start + n]
        for k in range(start + n + 1, len(words) - 1):
            if words[k] != ",":
                continue
            m = self.lists["contrasts"].at(words, k + 1)
            if m and k + 1 + m < len(words) and not self.verb_start(words[k + 1 + m]):
                out.tokens[k + 1 : k + 1 + m] = [made(verb.text, out.tokens[k + 1])]
                out.changed = True
                return


def _split_and(body: list[Token]) -> list[list[Token]]:
    """A wish's conjuncts: \"the curtains closed and the light on\"."""
    parts: list[list[Token]] = [[]]
    for t in body:
        if t.text == "and" and parts[-1]:
            parts.append([])
        elif t.text != "," or not parts[-1]:
            parts[-1].append(t)
    return [p for p in parts if p]
