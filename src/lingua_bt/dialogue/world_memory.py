"""What the person taught about the world itself, kept for the next session: named places and
told facts (``memory.facts``), and the log of lessons, places and rules that "forget that" reads
(``forgetting.Lessons``).

A session opens its world memory on its methods directory: the places and facts of earlier
sessions come back into the fresh world, and every change (a place named, moved or renamed, a fact
told, a place forgotten) is written at once. Facts are kept only about lasting things, the named
places and the world's fixtures, not about blocks that come and go.
"""

from __future__ import annotations

from pathlib import Path

from lingua_bt import messages
from lingua_bt.dialogue.forgetting import Lesson, Lessons
from lingua_bt.domains.base import Domain
from lingua_bt.errors import MethodFileError, StoreError
from lingua_bt.memory.facts import FactStore, Taught
from lingua_bt.trees.runtime import Runtime


class WorldMemory:
    """The taught part of one domain's world, and the log of what was taught."""

    def __init__(self, domain: Domain, runtime: Runtime, methods_dir: Path | None) -> None:
        self.domain, self.runtime = domain, runtime
        self.store = FactStore(methods_dir, domain.name) if methods_dir is not None else None
        self.lessons = Lessons()
        self.built = domain.kb.stored_facts()  # the world's own facts, before any lesson
        self.saved = Taught()
        self.refused = False  # the last write failed (said once)

    def restore(self) -> MethodFileError | None:
        """Bring back what earlier sessions taught; the problem, if the file is unreadable."""
        if self.store is None:
            return None
        try:
            taught = self.store.load()
        except MethodFileError as err:
            return err
        kb = self.domain.kb
        self.domain.restore(taught.things)
        for fact in taught.facts:
            if all(t in kb for t in fact[1:]):
                kb.assert_fact(*fact)
        self.saved = self.taught()
        return None

    def taught(self) -> Taught:
        """The places named and the facts told that a new session of this domain can use."""
        kb = self.domain.kb
        things = self.domain.taught()
        lasting = {t.id for t in things} | {t.id for t in kb.things() if t.id == t.type}
        facts = sorted(
            fact
            for fact in kb.stored_facts() - self.built
            if all(term in lasting for term in fact[1:])
        )
        return Taught(things, facts)

    def save(self) -> None:
        """Write what is taught now; a disk that refuses is said once, and nothing stops."""
        if self.store is None:
            return
        self.saved = self.taught()  # kept in this session either way: no retry every tick
        try:
            self.store.save(self.saved)
            self.refused = False
        except StoreError as err:
            if not self.refused:
                self.runtime.say(messages.world_not_saved(err.message))
            self.refused = True

    def named(self, name: str) -> None:
        """A place was named, moved or renamed."""
        if name in self.domain.kb:
            self.lessons.add(Lesson("place", name, name.replace("_", " ")))
        self.save()

    def forget_place(self, name: str) -> None:
        self.domain.kb.remove(name)
        self.lessons.drop("place", name)
        self.save()

    def after_tick(self) -> None:
        """Log new rules ("do not ..."), and keep newly told facts."""
        logged = {i.key for i in self.lessons.items if i.kind == "rule"}
        for key, words in self.runtime.prohibited.items():
            if key not in logged:
                self.lessons.add(Lesson("rule", key, words))
        if self.store is not None and self.taught().facts != self.saved.facts:
            self.save()
