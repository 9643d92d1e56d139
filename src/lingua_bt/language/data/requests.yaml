# How people wrap a request: the words around the instruction, read by language/requests/.
#
# Each list is a class of phrasing, written as people say it (contractions are split as the
# tokenizer splits them: "I'd" is "i would", "don't" "do not"). A phrase matches whole words, at
# the start of a sentence or of a clause ("..., and", "but", "then"), unless its section says
# otherwise. Nothing here names a thing of any world.

format: 1

# Where a turn's sentences end; after which words a clause starts ("..., but try not to ...");
# what may come before an opener ("And, if possible, ..."); marks that end a sentence's words.
sentence_ends: [".", "!", "?"]
# A speaker taking back what they just said in the same turn ("put it in the bin, no wait, in the
# box"): what follows replaces the instruction, or the part of it it starts like.
self_repairs: [no wait, oh wait, wait no, no sorry, sorry i mean, i mean, or rather, no no]
clause_breaks: [",", and, but, then, ";", or, so]
leads: [and, ",", then, but]

# A sentence made only of these is courtesy, not a request ("Thanks!", "Hello there.").
courtesies: [thanks, thank you, thanks a lot, thanks so much, thank you so much, thank you very much,
             thanks very much, many thanks, cheers, much appreciated, that would be great,
             that would be lovely, that would be wonderful, that would be perfect, that is great,
             that is perfect, great, perfect, lovely, wonderful, brilliant, awesome, hello, hi, hey,
             hello there, hi there, hey there, good morning, good afternoon, good evening, excuse me,
             sorry, sorry to bother you, sorry to trouble you, pardon me, please, oh, um, uh,
             erm, er, hmm, well, you are a star, appreciate it, i appreciate it, thanks again,
             thank you again, no rush, take your time, whenever you can, that was great,
             that was lovely, that was perfect, that was wonderful, that was delicious,
             that was brilliant, that was kind, that is kind, that is lovely, you are very kind]

# Dropped at the start of a sentence (only there: "so" later may be "so that"): greetings,
# hesitations, discourse words, conditions that only make the request polite. Not "actually":
# it opens a correction of a lesson (closed_class.yaml ``corrections``).
openers: [hello, hi, hey, hello there, hi there, good morning, good afternoon, good evening,
          excuse me, sorry, sorry to bother you, sorry to trouble you, pardon me, um, uh, erm, er,
          hmm, oh, ah, well, so, okay so, ok so, alright, all right, also, oh and, and also,
          one more thing, by the way, if you do not mind, if you would not mind, when you get a chance,
          when you have a moment, if you have a moment, if you get a chance, if you can, if possible,
          when you get a moment, when you get a minute, when you have a minute, when you have a second,
          when you have time, when you get time, whenever you can, if it is not too much trouble,
          if it is no trouble, if that is okay, if that is ok, if that is alright, if that is all right,
          if you would, if you please, thanks, thank you, pls, plz, when you are done,
          when you are finished, once you are done, once you are finished, when you are free,
          when you are ready, umm, ummm, uhm, uhh, hm, hmmm, i guess, i think, i suppose, i reckon,
          i believe]

# Dropped at the end of a sentence or clause; inside a sentence, before one of
# ``closer_followers`` ("lower it a little and ...", "..., if you can, and ...").
closer_followers: [and, but, then]
closers: [please, thanks, thank you, thanks a lot, thank you so much, thank you very much, if you can,
          if you could, if you do not mind, if you would not mind, when you get a chance,
          when you have a moment, if you have a moment, if possible, if it is possible, if you have time,
          whichever is easier, whichever is easiest, whichever you prefer, either is fine,
          either one is fine, either will do, either would be fine, for me please, please and thank you,
          would you, could you, will you, can you, a bit, a little, a little bit, please and thanks,
          right away, as soon as possible, asap, when you can, pls, plz, cheers, would be great,
          would be lovely, would be nice, would be perfect, would be wonderful, would be appreciated,
          would be good, would be fantastic, would be brilliant, if that is easier, if that is easiest,
          if that is simpler, if that is quicker, if that is better, if it is easier, if you prefer,
          if you like, whichever is quicker, when you get a moment, when you have a minute,
          if it is no trouble, if it is not too much trouble, if that is okay, if that is ok,
          for now, for the moment, for the time being, for a moment, for the minute,
          at all times, all the time, the whole time,
          when you are done, when you are finished, once you are done, once you are finished,
          when you are free, when you are ready, once you are free, too, as well, whichever you have,
          whichever is available, whichever you can, a notch, a touch, a few degrees, slightly,
          just in case, in case, if you have a minute, if you have a second, if you get a minute,
          i guess, i think, i suppose, i reckon, i believe]

# Dropped before the imperative they introduce ("Could you bring ...", "I'd be grateful if you
# could wipe ..."), longest first. Not "you can" / "feel free to": the grammar reads those as
# permission (closed_class.yaml ``permissions``), a polite instruction when no rule forbids it.
request_prefixes: [could you, could you please, can you, can you please, would you, would you please,
                   will you, will you please, would you be able to, would you be so kind as to,
                   would you kindly, could you kindly, be so kind as to, would it be possible to,
                   would it be possible for you to, is it possible to, is it possible for you to,
                   do you think you could, do you think you can, i was wondering if you could,
                   i wonder if you could, i was hoping you could, i would be grateful if you could,
                   i would be grateful if you would, i would appreciate it if you could,
                   i would appreciate it if you would, i would appreciate if you could,
                   it would be great if you could, it would be lovely if you could,
                   i would love it if you could, if you could, kindly, please, kindly remember to,
                   remember to, please remember to, do not forget to, please do not forget to,
                   could you possibly, can you possibly, could you maybe, i need you to, i want you to,
                   i would like you to, i would love you to, could i ask you to, can i ask you to,
                   may i ask you to, i must ask you to, go ahead and, you could, you should, you might, maybe you could, perhaps you could, just,
                   be sure to, make sure to, make sure you, be sure you, try to, please try to,
                   quickly, now, could someone, can someone, would someone, could somebody,
                   can somebody, can anyone, could anyone, go and, come and, try and, please go and]

# "Would you mind closing the curtain?": the -ing verb after these is the imperative.
gerund_prefixes: [would you mind, do you mind, would you mind maybe, how about, what about,
                  could you try, can you try]

# "I'd like a coffee", "Can I have the bill": what the person wants to have. The rest becomes
# "make sure X is Y" when it ends in a state ("I'd like the curtains closed"), a request to do
# what a participle says ("I'd like it delivered to table 2"), else a request to bring it.
wish_prefixes: [i would like, i would love, i would like to have, i would love to have, i want,
                i wanted, i need, i will have, i will take, i will get, can i have, could i have,
                may i have, can i get, could i get, may i get, can we have, could we have, may we have,
                can we get, could we get, we would like, we would love, we want, we need, we will have,
                i would like to get, i would like to order, i would like to try, could i please have,
                can i please have, may i please have, could i please get, can i please get,
                i would prefer, i would rather have, i am after, i am looking for, we are after,
                i could use, i could do with, i fancy, could i trouble you for, can i trouble you for,
                could we trouble you for, i would be grateful for, we would be grateful for]
wish_request: bring me
state_request: make sure

# Phrasings of "do not": "try not to wake him", "make sure not to spill it", "avoid spilling it"
# (those in ``avoid_gerund`` take an -ing verb). "stop V-ing" is not one: said to a robot it cancels
# the job doing it (``dialogue/redirect.py``).
negating_prefixes: [try not to, please try not to, make sure not to, make sure you do not, be sure not to,
                    remember not to, please remember not to, take care not to, be careful not to,
                    you do not have to, you need not, i do not need you to, i do not want you to,
                    could you not, can you not, would you not, will you not, please not]
avoid_gerund: [avoid, try to avoid, please avoid, try and avoid, do not bother, please do not bother,
               refrain from, please refrain from]
negation: do not

# "Do bring a cake": an emphatic "do" before a verb goes (not "do not").
emphatic: [do, please do]

# "Can you check whether the light is on, and if not, switch it on": a condition that only points
# back at the one just said, a clause of its own (a comma follows), goes: its goal is said already.
condition_echoes: [if not, if so, if it is not, if it is, if they are not, if they are, if needed,
                   if that is the case, if that is not the case]

# "Make sure the chairs are arranged and the floor has been swept": each condition its own.
ensure_phrases: [make sure, make sure that, ensure, ensure that, check that, see that, be sure that]
# "Close the curtains in case someone comes": what follows says why, never a state to reach (the
# grammar reads it as a purpose; after a goal stated, which takes none, it is left out).
precautions: [in case, just in case]
# Other ways of saying "make sure" (the state request), said so at a clause start: "See to it that
# the curtains are open", "would you make certain the AC is on?".
ensure_paraphrases: [see to it that, see to it, make certain that, make certain, be certain that]

# "The yogurt should be on table 2", "the tray must go to bar 2", "table 2 needs a straw": what a
# thing or a place ought to have is wanted (a state to make sure of, or a thing to bring).
modal_states: [should be, must be, needs to be, need to be, has to be, have to be, ought to be,
               should stay, must stay]
modal_moves: [should go, must go, needs to go, need to go, has to go, have to go, goes,
              should be taken, must be taken, should be brought, must be brought]
needs: [needs, need, would like, wants, want, is waiting for, are waiting for, could use,
        could do with, would love, is asking for, are asking for, has asked for, have asked for,
        could really do with, could definitely do with, could certainly do with, really needs,
        really need, badly needs, badly need, could use some, is in need of, are in need of]

# "No need to bring a straw, just the milk drink": after a negated request, "just X" is X wanted.
contrasts: [just, only, but just, but only, instead, rather]

# "Either A or B": "either" goes when an "or" follows; "A, or perhaps B": the hedge goes.
choice_openers: [either]
hedges_after_or: [perhaps, maybe, possibly, alternatively, otherwise, if not, failing that,
                  instead, even, if you prefer, if that is easier]

# "table number two", "bar no. 2", "table #4": the word between a noun and its number goes.
number_words: [number, "no", num, nr]
ordinals: {first: 1, second: 2, third: 3, fourth: 4, fifth: 5, sixth: 6, seventh: 7, eighth: 8,
           ninth: 9, tenth: 10, eleventh: 11, twelfth: 12, "1st": 1, "2nd": 2, "3rd": 3, "4th": 4,
           "5th": 5, "6th": 6, "7th": 7, "8th": 8, "9th": 9, "10th": 10}

# "Keep the curtains closed", "leave the light on": a state to keep (make sure of).
state_verbs: [keep, leave]

# "It's so hot in here", "the floor is a bit sticky": after a copula, these only say how much.
intensifiers: [so, too, way too, far too, much too, very, really, quite, rather, a bit, a little,
               a little bit, kind of, sort of, pretty, terribly, awfully, super, incredibly,
               extremely, unbearably, rather too, getting, a tad]
copulas: [is, are, am, was, were, be, feels, looks, seems, gets, getting, feel, look, seem]
# "It's freezing in here", "it's chilly by the window": the "it" of the weather says how things are
# where the speaker is; the place after the state adds nothing the robot can use.
ambient_subjects: [it, everything, things]

# A sentence starting with one of these tells the person's own story ("Someone got hurt", "I cut my
# finger"): one that does not parse is left out of a turn that asks for something else.
story_subjects: [i, we, someone, somebody, everyone, everybody, nobody, it, this, that, there, my,
                 our, he, she, they, the, a, an]

# "I'm sitting at table 3": only where the speaker is.
location_verbs: [sitting, seated, sat, waiting, standing, over, right, based, stationed]

# A sentence that is only a noun phrase is an order when one of its things is said with one of
# these prepositions ("A slice of cake for the lounge"): a wish, as with a marker below.
order_prepositions: [for]

# "Deliver the cake to the lounge and the chocolate to table 8": a thing of a place list said with
# one of these ("... and the chocolate to table 8") is a second delivery with its verb left out,
# not a place of the first.
gap_prepositions: [to, "on", onto, in, into, at]

# A sentence that is only a noun phrase is a wish when one of these is said with it ("A coffee
# for table 1, please", "Just the bill").
wish_markers: [please, thanks, thank you, just, for me, for us, would be great, would be lovely,
               would be nice, would be perfect, would be wonderful, would be appreciated,
               would be good, would be fantastic, would be brilliant, too, as well, also]
