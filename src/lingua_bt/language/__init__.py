"""The language stage: English text to frames (``lingua_bt.frames``), or a typed error.

The stages, each a sub-package that imports only the ones before it (checked by
tests/test_architecture.py):

- ``lexicon``: the words. WordNet-generated open-class data and its loader, morphology and
  inflection, multi-word nouns, and the hand-written closed-class words indexed for tagging.
- ``syntax``: the shape. Tokens, the tagging lattice (every reading of every word, with a cost),
  the LALR grammar over word categories, and the best-first search over the lattice.
- ``semantics``: the local meaning. A lark Transformer, one method per grammar rule, turning a
  parse tree into drafts (mutable, span-carrying meaning; noun phrases, conditions, gapping).
- ``interpretation``: the frames. Prepositional-phrase attachment, anaphora and ellipsis,
  conditions and control, yes/no questions; drafts in, frozen frames out.
- ``parser``: the public entry point (``Parser``, ``parse``, ``ParseContext``, ``ParseResult``):
  runs the stages and chooses among readings.
"""
