"""The vocabulary: WordNet-generated open-class words (``wordnet``) with their morphology and
inflection, multi-word nouns (``compounds``) and the hand-written closed-class words
(``closed_class``)."""
