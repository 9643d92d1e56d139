"""Token repair before tagging: hyphenation, "'s" after a pronoun, fused phrasal verbs, free
relatives ("whoever" -> "person who")."""

from __future__ import annotations

from lingua_bt.language.lexicon.closed_class import ClosedClass
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.syntax.tokens import Token


def prepare(tokens: list[Token], lexicon: Lexicon, closed: ClosedClass) -> list[Token]:
    """Join ("re-arrange" -> "rearrange") or split ("x-box" -> "x" "box") unknown hyphenated;
    spell a free relative out ("whoever" -> "person who")."""
    words = closed.words
    out: list[Token] = []
    for k, tok in enumerate(tokens):
        word = tok.text
        if word == "'s" and out and out[-1].text in words.be_after:
            out.append(Token("is", tok.start, tok.end))
            continue
        clause_next = k + 1 < len(tokens) and tokens[k + 1].text not in words.break_words
        if clause_next and (
            word in words.free_relatives
            or (word == "who" and out and out[-1].text in words.prepositions)
        ):
            # "give it to whoever wants it", "hand it to who asks": a free relative names a
            # person by what they do: "a person who" (the relative clause rules apply)
            out.extend((Token("person", tok.start, tok.end), Token("who", tok.start, tok.end)))
            continue
        if word in words.free_relatives:  # "serve it to whomever": the clause left unsaid
            out.append(Token("person", tok.start, tok.end))
            continue
        clause_start = not out or out[-1].text in words.break_words
        split = _fused_phrasal(word, lexicon, words.particles) if clause_start else None
        if split is not None:  # "pickup books": a clause-initial fused phrasal verb
            verb, particle = split
            cut = tok.start + len(verb)
            out.extend((Token(verb, tok.start, cut), Token(particle, cut, tok.end)))
            continue
        if "-" in word and not lexicon.is_word(word) and word not in closed.by_first:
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


def _fused_phrasal(
    word: str, lexicon: Lexicon, particles: tuple[str, ...]
) -> tuple[str, str] | None:
    """ "pickup" -> ("pick", "up"): a word with no verb reading that is a phrasal verb run together.

    Only where a clause starts (the caller checks), where an imperative verb is expected; the
    noun "pickup" elsewhere ("the pickup truck") is left alone."""
    if any(r.pos == "verb" for r in lexicon.readings(word)):
        return None
    for particle in particles:
        verb = word[: -len(particle)]
        if (
            word.endswith(particle)
            and len(verb) >= 2
            and any(r.pos == "verb" and r.form == "VB" for r in lexicon.readings(verb))
            and lexicon.phrasal(verb, particle)
        ):
            return verb, particle
    return None
