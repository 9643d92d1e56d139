"""Frames from drafts: attachment of prepositional phrases, anaphora and ellipsis, conditions and
control structures (``builder``), and yes/no questions by undoing inversion (``questions``)."""
