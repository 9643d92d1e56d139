"""Phrase lists of ``data/requests.yaml`` as token sequences, matched longest first."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from lingua_bt.language.syntax.tokens import Token, tokenize


def words_of(phrase: str) -> tuple[str, ...]:
    """A phrase as the tokenizer splits it ("I'd like" -> ("i", "would", "like"))."""
    return tuple(t.text for t in tokenize(phrase))


@dataclass(frozen=True)
class Phrases:
    """A set of phrases, looked up by their first word; each match is the longest one."""

    by_first: dict[str, tuple[tuple[str, ...], ...]]

    @staticmethod
    def of(phrases: Iterable[str]) -> Phrases:
        table: dict[str, list[tuple[str, ...]]] = {}
        for phrase in phrases:
            words = words_of(phrase)
            if words:
                table.setdefault(words[0], []).append(words)
        return Phrases({k: tuple(sorted(v, key=len, reverse=True)) for k, v in table.items()})

    def at(self, words: Sequence[str], i: int) -> int:
        """The length of the longest phrase starting at ``words[i]`` (0: none)."""
        if i >= len(words):
            return 0
        for phrase in self.by_first.get(words[i], ()):
            if tuple(words[i : i + len(phrase)]) == phrase:
                return len(phrase)
        return 0

    def ending_at(self, words: Sequence[str], end: int) -> int:
        """The length of the longest phrase ending just before ``words[end]`` (0: none)."""
        best = 0
        for start in range(max(0, end - 8), end):
            n = self.at(words, start)
            if n == end - start and n > best:
                best = n
        return best

    def covers(self, words: Sequence[str], skip: frozenset[str] = frozenset()) -> bool:
        """Whether the words are nothing but these phrases (and words in ``skip``)."""
        i = 0
        while i < len(words):
            if words[i] in skip:
                i += 1
                continue
            n = self.at(words, i)
            if n == 0:
                return False
            i += n
        return True


def made(text: str, like: Token) -> Token:
    """A word the rewriting adds, spanning the original characters of the token it stands for."""
    return Token(text, like.start, like.end)
