# Round 8 of the newcomer phrasings (issue 23), written blind: by someone who had not read the
# grammar, the paraphrase bank, the parser code, docs/dialogue.md or any older set's entries,
# before any measurement. How people who just got the robot talk to it (kitchen, office, toys,
# workshop, non-native speakers, elderly people, recogniser-style lower case without
# punctuation, fillers): teach, query, verify (tag and negative questions too), correct, deny,
# confirm, forget, rename (label = the new name), undo, list; repairs ("X, I mean Y", "no
# wait", "actually", "sorry"), afterthoughts, proper names, possessives, partitives, plurals,
# polite and indirect forms, elliptical follow-ups.
#
# Expected labels are what the person means. Where I could not read the name policy I followed
# docs/interfaces.md ("the object name as said, without article or possessive"): a named
# possessor is dropped too ("grandpa's pipe" -> pipe); "one of my X" names one X (singular);
# a plural said as such stays plural; a container "box of matches" keeps its contents, but
# "a pair of pliers" names the pliers; proper names are lower case.
#
# Halves chosen before any measurement by alternation: entries 1, 3, 5, ... are `dev`,
# 2, 4, 6, ... `heldout` (the order is the order they were written in, grouped by topic).
#
# First run, before any change (code: main 9102977; this set as committed blind in 19de661),
# judged as tests/test_understanding_round6.py judges (intent, label, and kind where given):
#   dev     69/76 (0.908)
#   heldout 71/76 (0.934)
#   all    140/152 (0.921)
phrasings:
  - {split: dev, text: "um this is a rubber duck", intent: teach, label: "rubber duck"}
  - {split: heldout, text: "ok robot this here is my coffee mug", intent: teach, label: "coffee mug"}
  - {split: dev, text: "look look a frog", intent: teach, label: "frog"}
  - {split: heldout, text: "this thing name is tomato", intent: teach, label: "tomato"}
  - {split: dev, text: "please you remember, this is stapler", intent: teach, label: "stapler"}
  - {split: heldout, text: "i show you, this is calculator", intent: teach, label: "calculator"}
  - {split: dev, text: "this one we say it is a whisk", intent: teach, label: "whisk"}
  - {split: heldout, text: "could you learn this one for me? it's a pepper grinder", intent: teach, label: "pepper grinder"}
  - {split: dev, text: "would you be so kind as to remember that this is a teapot", intent: teach, label: "teapot"}
  - {split: heldout, text: "i'd like you to learn this, it's a screwdriver", intent: teach, label: "screwdriver"}
  - {split: dev, text: "uh like this is a spatula", intent: teach, label: "spatula"}
  - {split: heldout, text: "so um that is a uh ladle", intent: teach, label: "ladle"}
  - {split: dev, text: "memorise this: torch", intent: teach, label: "torch"}
  - {split: heldout, text: "remember this please it is a hole punch", intent: teach, label: "hole punch"}
  - {split: dev, text: "THIS IS A BLENDER", intent: teach, label: "blender"}
  - {split: heldout, text: "okay robot learn this one tin opener", intent: teach, label: "tin opener"}
  - {split: dev, text: "gonna show you a glue stick", intent: teach, label: "glue stick"}
  - {split: heldout, text: "the thing i'm holding is a sieve", intent: teach, label: "sieve"}
  - {split: dev, text: "this little one is a thimble", intent: teach, label: "thimble"}
  - {split: heldout, text: "it is called an allen key", intent: teach, label: "allen key"}
  - {split: dev, text: "i think this is called a trivet", intent: teach, label: "trivet"}
  - {split: heldout, text: "we call this the telly remote", intent: teach, label: "telly remote"}
  - {split: dev, text: "you can call this the blue boat", intent: teach, label: "blue boat"}
  - {split: heldout, text: "this is a, ah, what do you call it, a colander", intent: teach, label: "colander"}
  - {split: dev, text: "a wooden spoon", intent: teach, label: "wooden spoon"}
  - {split: heldout, text: "now a sponge", intent: teach, label: "sponge"}
  - {split: dev, text: "ok next one a tape measure", intent: teach, label: "tape measure"}
  - {split: heldout, text: "and this is the salt shaker", intent: teach, label: "salt shaker"}
  - {split: dev, text: "and the pepper", intent: teach, label: "pepper"}
  - {split: heldout, text: "here we have a lucky cat", intent: teach, label: "lucky cat"}
  - {split: dev, text: "her name is Dolly", intent: teach, label: "dolly"}
  - {split: heldout, text: "this is Bruno", intent: teach, label: "bruno"}
  - {split: dev, text: "this little guy is Percy", intent: teach, label: "percy"}
  - {split: heldout, text: "he is called mister wiggles", intent: teach, label: "mister wiggles"}
  - {split: dev, text: "my daughter calls it mr fluffy", intent: teach, label: "mr fluffy"}
  - {split: heldout, text: "we named him Sir Hops a lot", intent: teach, label: "sir hops a lot"}
  - {split: dev, text: "this is a cup i mean a mug", intent: teach, label: "mug"}
  - {split: heldout, text: "it's a spoon no wait a fork", intent: teach, label: "fork"}
  - {split: dev, text: "this is a hammer, actually no, it's a mallet", intent: teach, label: "mallet"}
  - {split: heldout, text: "this is a wrench sorry a spanner", intent: teach, label: "spanner"}
  - {split: dev, text: "this is a kettle. an old one, mind you", intent: teach, label: "kettle"}
  - {split: heldout, text: "this is a lamp, my wife's favourite", intent: teach, label: "lamp"}
  - {split: dev, text: "this is a fire engine, a red one", intent: teach, label: "fire engine"}
  - {split: heldout, text: "it's a jug, for the milk", intent: teach, label: "jug"}
  - {split: dev, text: "this is a pear... quite a ripe one", intent: teach, label: "pear"}
  - {split: heldout, text: "that's my stapler, don't let anyone take it", intent: teach, label: "stapler"}
  - {split: dev, text: "this is grandpa's pipe", intent: teach, label: "pipe"}
  - {split: heldout, text: "this is tom's lunchbox", intent: teach, label: "lunchbox"}
  - {split: dev, text: "this is my sister's hairbrush", intent: teach, label: "hairbrush"}
  - {split: heldout, text: "these are my car keys", intent: teach, label: "car keys"}
  - {split: dev, text: "these are scissors", intent: teach, label: "scissors"}
  - {split: heldout, text: "those are my reading glasses", intent: teach, label: "reading glasses"}
  - {split: dev, text: "this is one of my slippers", intent: teach, label: "slipper"}
  - {split: heldout, text: "it's one of the kids' crayons", intent: teach, label: "crayon"}
  - {split: dev, text: "that's one of our wine glasses", intent: teach, label: "wine glass"}
  - {split: heldout, text: "here's a box of matches", intent: teach, label: "box of matches"}
  - {split: dev, text: "this is a pair of pliers", intent: teach, label: "pliers"}
  - {split: heldout, text: "from now on this is the piggy bank", intent: teach, label: "piggy bank"}
  - {split: dev, text: "what's this then", intent: query, label: null}
  - {split: heldout, text: "and this one?", intent: query, label: null}
  - {split: dev, text: "do you know what this is", intent: query, label: null}
  - {split: heldout, text: "any idea what i've got here", intent: query, label: null}
  - {split: dev, text: "how about now?", intent: query, label: null}
  - {split: heldout, text: "what do you call this thing", intent: query, label: null}
  - {split: dev, text: "can you tell me what this is please", intent: query, label: null}
  - {split: heldout, text: "whats that", intent: query, label: null}
  - {split: dev, text: "and from the side?", intent: query, label: null}
  - {split: heldout, text: "you remember this one?", intent: query, label: null}
  - {split: dev, text: "what this is?", intent: query, label: null}
  - {split: heldout, text: "and what about this", intent: query, label: null}
  - {split: dev, text: "uh what's this one called again", intent: query, label: null}
  - {split: heldout, text: "tell me what i'm holding", intent: query, label: null}
  - {split: dev, text: "is this a pear?", intent: verify, label: "pear"}
  - {split: heldout, text: "is this my mug?", intent: verify, label: "mug"}
  - {split: dev, text: "this is the kettle, right?", intent: verify, label: "kettle"}
  - {split: heldout, text: "this isn't the duck, is it?", intent: verify, label: "duck"}
  - {split: dev, text: "isn't this the stapler?", intent: verify, label: "stapler"}
  - {split: heldout, text: "is it the frog", intent: verify, label: "frog"}
  - {split: dev, text: "would this be the tomato?", intent: verify, label: "tomato"}
  - {split: heldout, text: "is that the red pepper or not", intent: verify, label: "red pepper"}
  - {split: dev, text: "do you think this is a sandwich", intent: verify, label: "sandwich"}
  - {split: heldout, text: "it is a jug, yes?", intent: verify, label: "jug"}
  - {split: dev, text: "um is this one the piggy bank", intent: verify, label: "piggy bank"}
  - {split: heldout, text: "no it's a pear", intent: correct, label: "pear"}
  - {split: dev, text: "no, that's the mug", intent: correct, label: "mug"}
  - {split: heldout, text: "nope, wrong, it's the teapot", intent: correct, label: "teapot"}
  - {split: dev, text: "not the duck, the frog", intent: correct, label: "frog"}
  - {split: heldout, text: "no no it is a lemon", intent: correct, label: "lemon"}
  - {split: dev, text: "wrong, that one is a burger", intent: correct, label: "burger"}
  - {split: heldout, text: "actually it's a vase", intent: correct, label: "vase"}
  - {split: dev, text: "you're wrong, it's my piggy bank", intent: correct, label: "piggy bank"}
  - {split: heldout, text: "no silly that's a strawberry", intent: correct, label: "strawberry"}
  - {split: dev, text: "it's not a cup it's a bowl", intent: correct, label: "bowl"}
  - {split: heldout, text: "no, that's the sandwich, i mean the burger", intent: correct, label: "burger"}
  - {split: dev, text: "uh no its a tomato", intent: correct, label: "tomato"}
  - {split: heldout, text: "that's not right, it's the fire truck", intent: correct, label: "fire truck"}
  - {split: dev, text: "almost, it's a saucer", intent: correct, label: "saucer"}
  - {split: heldout, text: "nope", intent: deny, label: null}
  - {split: dev, text: "no that's wrong", intent: deny, label: null}
  - {split: heldout, text: "not exactly", intent: deny, label: null}
  - {split: dev, text: "no wait", intent: deny, label: null}
  - {split: heldout, text: "wrong one", intent: deny, label: null}
  - {split: dev, text: "hmm no", intent: deny, label: null}
  - {split: heldout, text: "not really", intent: deny, label: null}
  - {split: dev, text: "nah", intent: deny, label: null}
  - {split: heldout, text: "that's not it", intent: deny, label: null}
  - {split: dev, text: "yep", intent: confirm, label: null}
  - {split: heldout, text: "mm-hm", intent: confirm, label: null}
  - {split: dev, text: "yes that's the one", intent: confirm, label: null}
  - {split: heldout, text: "exactly", intent: confirm, label: null}
  - {split: dev, text: "correct", intent: confirm, label: null}
  - {split: heldout, text: "spot on", intent: confirm, label: null}
  - {split: dev, text: "uh huh", intent: confirm, label: null}
  - {split: heldout, text: "yes yes", intent: confirm, label: null}
  - {split: dev, text: "you got it", intent: confirm, label: null}
  - {split: heldout, text: "that's it", intent: confirm, label: null}
  - {split: dev, text: "forget the stapler", intent: forget, label: "stapler"}
  - {split: heldout, text: "please forget about the frog", intent: forget, label: "frog"}
  - {split: dev, text: "wipe the kettle from your memory", intent: forget, label: "kettle"}
  - {split: heldout, text: "delete the mug", intent: forget, label: "mug"}
  - {split: dev, text: "you can forget the tomato now", intent: forget, label: "tomato"}
  - {split: heldout, text: "don't remember the sponge anymore", intent: forget, label: "sponge"}
  - {split: dev, text: "remove the duck", intent: forget, label: "duck"}
  - {split: heldout, text: "erase the piggy bank", intent: forget, label: "piggy bank"}
  - {split: dev, text: "call the duck quackers from now on", intent: correct, label: "quackers", kind: rename}
  - {split: heldout, text: "rename the frog to freddy", intent: correct, label: "freddy", kind: rename}
  - {split: dev, text: "from today on the mug is called big apple", intent: correct, label: "big apple", kind: rename}
  - {split: heldout, text: "the teapot's new name is betty", intent: correct, label: "betty", kind: rename}
  - {split: dev, text: "let's call the piggy bank oinky instead", intent: correct, label: "oinky", kind: rename}
  - {split: heldout, text: "i want the stapler to be called clacky", intent: correct, label: "clacky", kind: rename}
  - {split: dev, text: "change the name of the jug to milk jug", intent: correct, label: "milk jug", kind: rename}
  - {split: heldout, text: "cancel that", intent: deny, label: null, kind: undo}
  - {split: dev, text: "undo", intent: deny, label: null, kind: undo}
  - {split: heldout, text: "take that back", intent: deny, label: null, kind: undo}
  - {split: dev, text: "scratch that", intent: deny, label: null, kind: undo}
  - {split: heldout, text: "oops undo that please", intent: deny, label: null, kind: undo}
  - {split: dev, text: "forget what i just said", intent: deny, label: null, kind: undo}
  - {split: heldout, text: "never mind that last one", intent: deny, label: null, kind: undo}
  - {split: dev, text: "you got those two backwards", intent: deny, label: null, kind: mixed_up}
  - {split: heldout, text: "you mixed them up, this one is the frog", intent: correct, label: "frog", kind: swap}
  - {split: dev, text: "it's the other way round", intent: deny, label: null, kind: mixed_up}
  - {split: heldout, text: "what do you know", intent: list, label: null}
  - {split: dev, text: "what have i taught you so far", intent: list, label: null}
  - {split: heldout, text: "which things can you recognise", intent: list, label: null}
  - {split: dev, text: "tell me all the things you know", intent: list, label: null}
  - {split: heldout, text: "what's in your memory", intent: list, label: null}
  - {split: dev, text: "list everything", intent: list, label: null}
  - {split: heldout, text: "what objects do you know about", intent: list, label: null}
  - {split: dev, text: "how many things do you know", intent: list, label: null}
  - {split: heldout, text: "hello robot", intent: other, label: null}
  - {split: dev, text: "thank you very much", intent: other, label: null}
  - {split: heldout, text: "good job", intent: other, label: null}
