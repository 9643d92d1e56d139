"""Unwrapping one sentence of a request: the instruction inside the politeness.

Each rule is a class of phrasing from ``data/requests.yaml``, applied to the tokens of one
sentence before it is parsed; what it leaves is an instruction the grammar reads:

==========================================  ==================================================
said                                        read as
==========================================  ==================================================
"Hi, could you please bring me X?"          "bring me X"            (opener, request prefix)
"I'd be grateful if you could wipe it"      "wipe it"
"Would you mind closing the curtain?"       "close the curtain"     (gerund prefix)
"Would you mind not leaving it there?"      "do not leave it there"
"I'd like a coffee at table 4"              "bring me a coffee at table 4"   (a wish)
"I'd like the curtains closed"              "make sure the curtains is closed" (a wished state)
"I'd like it delivered to table 2"          "deliver it to table 2"  (a wished participle)
"Keep the curtains closed"                  "make sure the curtains is closed" (a state kept)
"Avoid going near the bar"                  "do not go near the bar"  (avoid + -ing)
"See to it that the curtains are open"      "make sure the curtains are open"
"Try not to hang around the bar"            "do not hang around the bar"
"Either A or B", "A, or perhaps B"          "A or B"
"I'm sitting at table 3"                    "I am at table 3"
"..., thanks", "..., if you can"            (closers dropped; before "and"/"but"/"then" too)
==========================================  ==================================================

The clause rules (request prefixes, negations, "avoid") apply at the start of the sentence and
after each clause break ("..., but try not to ..."); openers and wishes only at its start. Nothing
here knows a world: "bring me" is what a wish for a thing means to any robot.
"""

from __future__ import annotations

from lingua_bt.language.requests.phrases import made
from lingua_bt.language.requests.rules import Unwrapped
from lingua_bt.language.requests.wishes import Wishes
from lingua_bt.language.syntax.tokens import Token


class Unwrapper(Wishes):
    """The rules of the module docstring (and of ``wishes``), over one configuration."""

    # --- the sentence ------------------------------------------------------------------------
    def unwrap(self, tokens: list[Token]) -> Unwrapped:
        words = [t.text for t in tokens]
        content = [w for w in words if w not in self.ends and w != ","]
        if content and self.lists["courtesies"].covers(content):
            kind = "thanks" if self.thanks & set(content) else "greeting"
            return Unwrapped([], courtesy=kind, changed=True)
        out = Unwrapped(list(tokens))
        out.wish = any(self.lists["wish_markers"].at(words, i) for i in range(len(words)))
        out.wish = out.wish or words[:1] == ["and"]  # "... a coffee? And a spoon.": more wished
        self._strip_openers(out)
        self._strip_closers(out)
        self._strip_inner_closers(out)
        self.wish(out)
        self.modal(out)
        self.contrast(out)
        self._clauses(out)
        self.ensure_each(out)
        self.there_is(out)
        self._choices(out)
        self._degrees(out)
        if out.request and out.tokens and out.tokens[-1].text == "?":
            out.tokens.pop()
        if not [t for t in out.tokens if t.text not in self.ends and t.text != ","]:
            return Unwrapped([], courtesy="greeting", changed=True)
        return out

    def _strip_openers(self, out: Unwrapped) -> None:
        openers = self.lists["openers"]
        while True:
            words = [t.text for t in out.tokens]
            start = self.lead(words)
            n = openers.at(words, start)
            if n == 0 or start + n >= len(words) or self._connective_at(words, start, n):
                return
            del out.tokens[start : start + n]
            if out.tokens[start : start + 1] and out.tokens[start].text == ",":
                del out.tokens[start]
            out.changed = True

    def _connective_at(self, words: list[str], start: int, n: int) -> bool:
        """Whether the opener's words begin a longer connective of the grammar ("so" of "so
        that", a purpose the grammar reads or refuses, never a discourse word to drop)."""
        return any(
            len(phrase) > n and tuple(words[start : start + len(phrase)]) == phrase
            for phrase in (tuple(str(p).split()) for p in self.config.words.control)
        )

    def _strip_closers(self, out: Unwrapped) -> None:
        closers = self.lists["closers"]
        while True:
            words = [t.text for t in out.tokens]
            end = len(words)
            while end and words[end - 1] in self.ends:
                end -= 1
            n = closers.ending_at(words, end)
            if n == 0 or end - n <= 0:
                return
            start = end - n
            if start and words[start - 1] == ",":
                start -= 1
            del out.tokens[start:end]
            out.changed = out.request = True  # "..., would you?" asks for nothing to be answered

    def _strip_inner_closers(self, out: Unwrapped) -> None:
        """Closers that end a clause before "and", "but" or "then" (``closer_followers``:
        "lower the temperature a little and turn on the light")."""
        closers = self.lists["closers"]
        followers = self.config.requests.closer_followers
        k = 1
        while k < len(out.tokens):
            words = [t.text for t in out.tokens]
            comma_then = words[k] == "," and k + 1 < len(words) and words[k + 1] in followers
            before = words[k] in followers or comma_then
            n = closers.ending_at(words, k) if before else 0
            start = k - n
            if n and start > 0 and (words[start - 1] == "," or words[start - 1] not in self.breaks):
                if words[start - 1] == ",":
                    start -= 1
                del out.tokens[start:k]
                out.changed = True
                k = start
            k += 1

    # --- clause starts -------------------------------------------------------------------------
    def _clauses(self, out: Unwrapped) -> None:
        i = 0
        while i < len(out.tokens):
            words = [t.text for t in out.tokens]
            at_start = i == 0 or words[i - 1] in self.breaks
            if at_start and self._clause_rule(out, i):
                out.changed = True
                continue  # look again at the same place: "please try not to ..."
            i += 1

    def _clause_rule(self, out: Unwrapped, i: int) -> bool:
        """Apply the first clause rule that matches at ``i``; True if it changed the tokens."""
        words = [t.text for t in out.tokens]
        lists = self.lists
        echo = lists["condition_echoes"].at(words, i)
        if echo and i + echo < len(words) and words[i + echo] == ",":
            del out.tokens[i : i + echo + 1]  # "..., and if not, switch it on" (a whole clause)
            return True
        emphatic = lists["emphatic"].at(words, i)
        if emphatic and i + emphatic < len(words) and self.verb_start(words[i + emphatic]):
            del out.tokens[i : i + emphatic]  # "do bring a cake" ("do not" is no verb)
            return True
        said_otherwise = lists["ensure_paraphrases"].at(words, i)
        if said_otherwise and i + said_otherwise < len(words):
            anchor = out.tokens[i]  # "see to it that S": "make sure S"
            out.tokens[i : i + said_otherwise] = [made(w, anchor) for w in self.state_request]
            out.request = True
            return True
        lengths = {
            name: lists[name].at(words, i)
            for name in ("request_prefixes", "gerund_prefixes", "negating_prefixes", "avoid_gerund")
        }
        name, n = max(lengths.items(), key=lambda kv: kv[1])
        if n == 0 or i + n >= len(words):
            return self.state_kept(out, i) or self.location(out, i) or self.made_state(out, i)
        anchor = out.tokens[i]
        rest = out.tokens[i + n :]
        if name == "request_prefixes":
            out.tokens[i:] = rest
            out.request = True
            return True
        if name in ("gerund_prefixes", "avoid_gerund"):
            negated = name == "avoid_gerund"
            if name == "gerund_prefixes" and rest[0].text == "not" and len(rest) > 1:
                negated, rest = True, rest[1:]  # "would you mind not leaving it there?"
            base = self.base_of_gerund(rest[0].text)
            if base is None:
                return False  # "avoid the bar": a verb of its own
            verb = made(base, rest[0])
            negation = [made(w, anchor) for w in self.negation] if negated else []
            out.tokens[i:] = [*negation, verb, *rest[1:]]
            out.request = True
            return True
        out.tokens[i:] = [*(made(w, anchor) for w in self.negation), *rest]  # negating
        out.request = True  # "could you not ...?" asks for nothing to be answered
        return True

    # --- wishes -----------------------------------------------------------------------------
    def _degrees(self, out: Unwrapped) -> None:
        """ "it's so hot in here" -> "it is hot in here": after a copula (and "not"), before a
        state."""
        intensifiers = self.lists["intensifiers"]
        copulas = self.config.requests.copulas
        k = 1
        while k < len(out.tokens):
            words = [t.text for t in out.tokens]
            after = words[k - 1] in copulas or (
                words[k - 1] == "not" and words[k - 2 : k - 1] and words[k - 2] in copulas
            )
            n = intensifiers.at(words, k) if after else 0
            if n and k + n < len(words) and self.is_state(words[k + n]):
                del out.tokens[k : k + n]
                out.changed = True
            k += 1
        self._ambient(out)

    def _ambient(self, out: Unwrapped) -> None:
        """ "it is freezing in here" -> "it is freezing": the weather's "it" and a state."""
        words = [t.text for t in out.tokens]
        r = self.config.requests
        for k in range(len(words) - 2):
            at_start = k == 0 or words[k - 1] in self.breaks
            if not at_start or words[k] not in r.ambient_subjects or words[k + 1] not in r.copulas:
                continue
            if not self.is_state(words[k + 2]) or words[k + 2] in self.config.words.prepositions:
                continue  # "it is on the table" says where it is
            end = self.clause_end(words, k + 3)
            if end > k + 3:
                del out.tokens[k + 3 : end]
                out.changed = True
            return

    # --- choices ------------------------------------------------------------------------------
    def _thing_at(self, words: list[str], i: int) -> bool:
        """Whether a noun phrase, not a verb, starts at ``i``."""
        return i < len(words) and self.np_start(words[i]) and not self.verb_start(words[i])

    def _choices(self, out: Unwrapped) -> None:
        words = [t.text for t in out.tokens]
        openers = set(self.config.requests.choice_openers)
        for k in range(len(words) - 1, -1, -1):
            if words[k] in openers and "or" in words[k + 1 :]:
                del out.tokens[k]
                out.changed = True
        hedges = self.lists["hedges_after_or"]
        k = 0
        while k < len(out.tokens):
            if out.tokens[k].text == "or":
                words = [t.text for t in out.tokens]
                n = hedges.at(words, k + 1)
                if not n and words[k + 1 : k + 2] == ["else"] and self._thing_at(words, k + 2):
                    n = 1  # "..., or else a sandwich": a choice; "or else open it" is ELSE
                if n:
                    del out.tokens[k + 1 : k + 1 + n]
                    if k + 1 < len(out.tokens) and out.tokens[k + 1].text == ",":
                        del out.tokens[k + 1]
                    out.changed = True
            k += 1
