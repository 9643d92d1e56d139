"""The shape of an utterance: tokens, a lattice of tagged readings, the grammar over word
categories (``grammar.lark``) and the best-first search that parses the lattice with it."""
