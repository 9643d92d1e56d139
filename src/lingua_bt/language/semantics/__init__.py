"""Local meaning: a lark Transformer (``transformer``, with the rules of noun phrases and
conditions mixed in) that turns a parse tree into drafts (``drafts``)."""
