"""Requests as people make them: several sentences, politeness, wishes, constraints, choices.

The grammar reads one instruction. A person asks in a turn of several sentences, wrapped in
courtesy ("Hi! Could you bring me a latte at table 4? And please don't leave the crisps on the
counter. Thanks!"). This stage stands between the tokens and the parse of each sentence:

1. ``numbers``: numbered names written one way ("table number two", "bar no. 2", "the second
   table" -> "table 2");
2. ``turns.sentences``: the turn cut at its sentence marks (".", "!", "?");
3. ``wrappers.Unwrapper``: each sentence unwrapped to the instruction inside (see its table);
   a sentence of thanks or greetings is courtesy;
4. the parser parses each sentence, carrying the topic from one to the next ("Make a coffee.
   Then bring it to table 6": "it" is the coffee), and ``turns.combine`` joins them in order.

A turn that is one sentence with nothing to unwrap is parsed exactly as before.
"""
