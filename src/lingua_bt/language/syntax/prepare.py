"""Token repair before tagging: hyphenation, "'s" after a pronoun, fused phrasal verbs, free
relatives ("whoever" -> "person who")."""

from __future__ import annotations

from lingua_bt.language.lexicon.closed_class import BE_AFTER, BREAK_WORDS, closed_class
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.syntax.tokens import Token

_FREE_RELATIVES = frozenset({"whoever", "whomever", "whosoever"})


def prepare(tokens: list[Token], lexicon: Lexicon) -> list[Token]:
    """Join ("re-arrange" -> "rearrange") or split ("x-box" -> "x" "box") unknown hyphenated;
    spell a free relative out ("whoever" -> "person who")."""
    out: list[Token] = []
    for k, tok in enumerate(tokens):
        word = tok.text
        if word == "'s" and out and out[-1].text in BE_AFTER:
            out.append(Token("is", tok.start, tok.end))
            continue
        clause_next = k + 1 < len(tokens) and tokens[k + 1].text not in BREAK_WORDS
        if clause_next and (
            word in _FREE_RELATIVES
            or (word == "who" and out and out[-1].text in closed_class().words("prepositions"))
        ):
            # "give it to whoever wants it", "... to who wants it": a free relative names a
            # person by what they do: "a person who" (the relative clause rules apply)
            out.extend((Token("person", tok.start, tok.end), Token("who", tok.start, tok.end)))
            continue
        if word in _FREE_RELATIVES:  # "serve it to whomever": the clause left unsaid
            out.append(Token("person", tok.start, tok.end))
            continue
        split = _fused_phrasal(word, lexicon) if not out or out[-1].text in BREAK_WORDS else None
        if split is not None:  # "pickup books": a clause-initial fused phrasal verb
            verb, particle = split
            cut = tok.start + len(verb)
            out.extend((Token(verb, tok.start, cut), Token(particle, cut, tok.end)))
            continue
        if "-" in word and not lexicon.is_word(word) and word not in closed_class().by_first:
            joined = word.replace("-", "")
            if lexicon.is_word(joined):
                out.append(Token(joined, tok.start, tok.end))
                continue
            pos = tok.start
            for part in word.split("-"):
                out.append(Token(part, pos, pos + len(part)))
                pos += len(part) + 1
            continue
        out.append(tok)
    return out


def _fused_phrasal(word: str, lexicon: Lexicon) -> tuple[str, str] | None:
    """ "pickup" -> ("pick", "up"): a word with no verb reading that is a phrasal verb run together.

    Only where a clause starts (the caller checks), where an imperative verb is expected; the
    noun "pickup" elsewhere ("the pickup truck") is left alone."""
    if any(r.pos == "verb" for r in lexicon.readings(word)):
        return None
    for particle in closed_class().data["particles"]:
        verb = word[: -len(particle)]
        if (
            word.endswith(particle)
            and len(verb) >= 2
            and any(r.pos == "verb" and r.form == "VB" for r in lexicon.readings(verb))
            and lexicon.phrasal(verb, particle)
        ):
            return verb, particle
    return None
