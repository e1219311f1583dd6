# Round 10 of the newcomer phrasings, written blind before any change (session 6, 2026-12-18)
# by the round-10 held-out helper, who had not read the grammar, the parser code, the
# paraphrase banks, docs/dialogue.md, docs/speech.md or any older set's entries (only the
# first 20 lines of phrasings_en_round8.yaml, for the format). How people who just got the
# robot talk to it: kitchen, office, toys, garage, bathroom; children, elderly people,
# non-native speakers, recogniser-style lower case without punctuation, fillers (um, uh,
# like), repairs ("X, I mean Y", "no wait", "actually", "sorry"), afterthoughts after the
# name, proper names and pet names, possessives, plurals, partitives, polite and indirect
# forms, elliptical follow-ups, tag and negative questions, words to someone else first.
# Intents: teach, query, verify, correct, deny, confirm, forget, rename (label = the new
# name), undo, list, other. All entries are held out (`split: heldout`): never tune on them.
#
# Expected labels are what the person means, following docs/interfaces.md ("the object name
# as said, without article or possessive"): adjectives the person says stay ("my red mug" ->
# red mug); a named possessor is dropped ("my dad's hammer" -> hammer); "one of my X" names
# one X; a plural said as such stays plural; a measure or piece word is dropped ("a pair of
# tin snips" -> tin snips, "a piece of chalk" -> chalk, "some tinfoil" -> tinfoil) but a
# container keeps its contents ("a bag of flour"); a repair keeps the last name; an
# afterthought after the name is not part of it; proper names are lower case. A tag question
# or a negative question about a name is `verify` of that name. `label` is null where no
# object is named.
#
# First run, before any change (code: branch round10 at 0805428, unchanged; this set as
# committed blind in dbebb61), with teachbot.dialogue.understanding.parse (the brief's
# `Parser` has no such name; parse() is the bundled-grammar parser the tests use): an entry is
# right when intent and label (lower case) match; rename and undo, which the parser gives as a
# Parse.kind ('rename', 'undo') and not as an Intent, are right when that kind matches, and
# any other intent is right only when str(intent) matches and the kind is neither of those.
#   heldout  193/216 right
#   teach 86/96, query 17/17, verify 13/17, correct 15/17, deny 7/8, confirm 9/10,
#   forget 8/10, rename 8/10, undo 7/8, list 8/8, other 15/15
# (ignoring kind outside rename/undo also gives 193/216). The 23 failing lines are in
# /work/round10/first_run_failures.txt, for the lead; not looked at, nothing tuned.
phrasings:
  # --- teach: kitchen
  - {split: heldout, text: "this is a colander", intent: teach, label: "colander"}
  - {split: heldout, text: "this here is my grandmother's teapot", intent: teach, label: "teapot"}
  - {split: heldout, text: "um this is uh a whisk", intent: teach, label: "whisk"}
  - {split: heldout, text: "that's the garlic press", intent: teach, label: "garlic press"}
  - {split: heldout, text: "look, a rolling pin", intent: teach, label: "rolling pin"}
  - {split: heldout, text: "this one's called a spatula", intent: teach, label: "spatula"}
  - {split: heldout, text: "ok so this is a ladle, for soup", intent: teach, label: "ladle"}
  - {split: heldout, text: "this is a sieve, I mean a strainer", intent: teach, label: "strainer"}
  - {split: heldout, text: "here is one of my wooden spoons", intent: teach, label: "wooden spoon"}
  - {split: heldout, text: "these are chopsticks", intent: teach, label: "chopsticks"}
  - {split: heldout, text: "this is some tinfoil", intent: teach, label: "tinfoil"}
  - {split: heldout, text: "this is a bag of flour", intent: teach, label: "bag of flour"}
  - {split: heldout, text: "this is the cheese grater my sister gave me", intent: teach, label: "cheese grater"}
  - {split: heldout, text: "it's a measuring jug, no wait, a measuring cup", intent: teach, label: "measuring cup"}
  - {split: heldout, text: "this is an ice cream scoop", intent: teach, label: "ice cream scoop"}
  - {split: heldout, text: "this is a pizza cutter", intent: teach, label: "pizza cutter"}
  - {split: heldout, text: "here's a tea towel", intent: teach, label: "tea towel"}
  - {split: heldout, text: "this is a pan, sorry, a pot", intent: teach, label: "pot"}
  - {split: heldout, text: "this is a fork, actually no, a spork", intent: teach, label: "spork"}
  - {split: heldout, text: "it's a cup no wait it's a beaker", intent: teach, label: "beaker"}
  - {split: heldout, text: "hang on tom, this is a trivet", intent: teach, label: "trivet"}
  - {split: heldout, text: "please learn this: a lunchbox", intent: teach, label: "lunchbox"}
  - {split: heldout, text: "could you remember that this is a thermos", intent: teach, label: "thermos"}
  - {split: heldout, text: "i'd like you to know this is a cake tin", intent: teach, label: "cake tin"}
  - {split: heldout, text: "would you mind learning this one, it's a salad spinner", intent: teach, label: "salad spinner"}
  # --- teach: office
  - {split: heldout, text: "this is call a stapler", intent: teach, label: "stapler"}
  - {split: heldout, text: "this one name is hole punch", intent: teach, label: "hole punch"}
  - {split: heldout, text: "i show you, this is highlighter", intent: teach, label: "highlighter"}
  - {split: heldout, text: "this is a paperclip", intent: teach, label: "paperclip"}
  - {split: heldout, text: "let me show you my headphones", intent: teach, label: "headphones"}
  - {split: heldout, text: "this thing is a usb stick", intent: teach, label: "usb stick"}
  - {split: heldout, text: "you see this? it's a mouse pad", intent: teach, label: "mouse pad"}
  - {split: heldout, text: "this is a sticky pad, sorry, a notepad", intent: teach, label: "notepad"}
  - {split: heldout, text: "this is a label maker by the way", intent: teach, label: "label maker"}
  - {split: heldout, text: "this is my phone charger", intent: teach, label: "phone charger"}
  - {split: heldout, text: "this is a piece of chalk", intent: teach, label: "chalk"}
  - {split: heldout, text: "this is an extension cord, the long one", intent: teach, label: "extension cord"}
  - {split: heldout, text: "this is the remote control for the telly", intent: teach, label: "remote control"}
  - {split: heldout, text: "this object it is a pencil sharpener", intent: teach, label: "pencil sharpener"}
  - {split: heldout, text: "i want you learn this, it is rubber", intent: teach, label: "rubber"}
  # --- teach: garage
  - {split: heldout, text: "here's the tape measure", intent: teach, label: "tape measure"}
  - {split: heldout, text: "this is a socket wrench", intent: teach, label: "socket wrench"}
  - {split: heldout, text: "this is my dad's hammer", intent: teach, label: "hammer"}
  - {split: heldout, text: "that's a spirit level", intent: teach, label: "spirit level"}
  - {split: heldout, text: "these are pliers", intent: teach, label: "pliers"}
  - {split: heldout, text: "a pair of tin snips", intent: teach, label: "tin snips"}
  - {split: heldout, text: "this is a screwdriver, the one with the yellow handle", intent: teach, label: "screwdriver"}
  - {split: heldout, text: "um this is an oil filter i think", intent: teach, label: "oil filter"}
  - {split: heldout, text: "this is a bolt", intent: teach, label: "bolt"}
  - {split: heldout, text: "this is a nut, the metal kind", intent: teach, label: "nut"}
  - {split: heldout, text: "you're looking at a carburettor", intent: teach, label: "carburettor"}
  - {split: heldout, text: "this is called a torque wrench", intent: teach, label: "torque wrench"}
  - {split: heldout, text: "this is a bike pump", intent: teach, label: "bike pump"}
  - {split: heldout, text: "that there is a grease gun", intent: teach, label: "grease gun"}
  - {split: heldout, text: "this is a bit of sandpaper", intent: teach, label: "sandpaper"}
  - {split: heldout, text: "these are some cable ties", intent: teach, label: "cable ties"}
  # --- teach: bathroom
  - {split: heldout, text: "this is a toothbrush", intent: teach, label: "toothbrush"}
  - {split: heldout, text: "thats my razor", intent: teach, label: "razor"}
  - {split: heldout, text: "this is the loofah", intent: teach, label: "loofah"}
  - {split: heldout, text: "this is a hair dryer, the travel one", intent: teach, label: "hair dryer"}
  - {split: heldout, text: "these are cotton buds", intent: teach, label: "cotton buds"}
  - {split: heldout, text: "here you go, a shower cap", intent: teach, label: "shower cap"}
  - {split: heldout, text: "so um yeah this is the plunger", intent: teach, label: "plunger"}
  - {split: heldout, text: "right, this is a squeegee", intent: teach, label: "squeegee"}
  - {split: heldout, text: "here we have a toilet brush", intent: teach, label: "toilet brush"}
  - {split: heldout, text: "i'm holding a sponge", intent: teach, label: "sponge"}
  - {split: heldout, text: "this is like a lint roller", intent: teach, label: "lint roller"}
  - {split: heldout, text: "this is some dental floss", intent: teach, label: "dental floss"}
  # --- teach: toys, children, pets, proper names
  - {split: heldout, text: "robot robot this is my unicorn", intent: teach, label: "unicorn"}
  - {split: heldout, text: "dis is my dinosaur", intent: teach, label: "dinosaur"}
  - {split: heldout, text: "look robot its a choo choo train", intent: teach, label: "choo choo train"}
  - {split: heldout, text: "that's my lego man", intent: teach, label: "lego man"}
  - {split: heldout, text: "this is a skipping rope", intent: teach, label: "skipping rope"}
  - {split: heldout, text: "this is a marble, a blue one", intent: teach, label: "marble"}
  - {split: heldout, text: "these are my crayons", intent: teach, label: "crayons"}
  - {split: heldout, text: "this is a fidget spinner", intent: teach, label: "fidget spinner"}
  - {split: heldout, text: "this my teddy", intent: teach, label: "teddy"}
  - {split: heldout, text: "this is mister snuggles", intent: teach, label: "mister snuggles"}
  - {split: heldout, text: "meet Fluffy", intent: teach, label: "fluffy"}
  - {split: heldout, text: "this is Biscuit's squeaky bone", intent: teach, label: "squeaky bone"}
  - {split: heldout, text: "this is Rex, my little brother's dinosaur", intent: teach, label: "rex"}
  - {split: heldout, text: "this is a spinning top", intent: teach, label: "spinning top"}
  # --- teach: elderly people
  - {split: heldout, text: "now then, this is what we call a thimble", intent: teach, label: "thimble"}
  - {split: heldout, text: "this, dear, is a darning mushroom", intent: teach, label: "darning mushroom"}
  - {split: heldout, text: "this is my hearing aid, don't lose it", intent: teach, label: "hearing aid"}
  - {split: heldout, text: "this is a magnifying glass", intent: teach, label: "magnifying glass"}
  - {split: heldout, text: "oh and this is the pill box", intent: teach, label: "pill box"}
  - {split: heldout, text: "this is a corkscrew my late husband bought in spain", intent: teach, label: "corkscrew"}
  # --- teach: non-native speakers
  - {split: heldout, text: "this one is how you say a bottle opener", intent: teach, label: "bottle opener"}
  - {split: heldout, text: "is call nutcracker", intent: teach, label: "nutcracker"}
  - {split: heldout, text: "we call this a bin bag", intent: teach, label: "bin bag"}
  - {split: heldout, text: "this is the mop, for the floor", intent: teach, label: "mop"}
  - {split: heldout, text: "here are the car keys", intent: teach, label: "car keys"}
  - {split: heldout, text: "those are dice", intent: teach, label: "dice"}
  - {split: heldout, text: "and this one is a clothes peg", intent: teach, label: "clothes peg"}
  - {split: heldout, text: "some bubble wrap", intent: teach, label: "bubble wrap"}
  # --- query
  - {split: heldout, text: "what's that then", intent: query, label: null}
  - {split: heldout, text: "do you know what this is", intent: query, label: null}
  - {split: heldout, text: "what would you call this", intent: query, label: null}
  - {split: heldout, text: "what is this thing", intent: query, label: null}
  - {split: heldout, text: "any idea what this is?", intent: query, label: null}
  - {split: heldout, text: "um what's this one", intent: query, label: null}
  - {split: heldout, text: "and this one?", intent: query, label: null}
  - {split: heldout, text: "what about this", intent: query, label: null}
  - {split: heldout, text: "can you tell me what i'm holding", intent: query, label: null}
  - {split: heldout, text: "what it is this", intent: query, label: null}
  - {split: heldout, text: "tell me the name of this", intent: query, label: null}
  - {split: heldout, text: "whats this called", intent: query, label: null}
  - {split: heldout, text: "do you remember this one", intent: query, label: null}
  - {split: heldout, text: "what have i got here", intent: query, label: null}
  - {split: heldout, text: "robot what is it", intent: query, label: null}
  - {split: heldout, text: "and now this?", intent: query, label: null}
  - {split: heldout, text: "so what do we call this one", intent: query, label: null}
  # --- verify (tag and negative questions too)
  - {split: heldout, text: "is this a colander?", intent: verify, label: "colander"}
  - {split: heldout, text: "this is a whisk, right?", intent: verify, label: "whisk"}
  - {split: heldout, text: "it's a ladle, isn't it", intent: verify, label: "ladle"}
  - {split: heldout, text: "isn't this the garlic press?", intent: verify, label: "garlic press"}
  - {split: heldout, text: "is that my hammer", intent: verify, label: "hammer"}
  - {split: heldout, text: "would you say this is a trowel", intent: verify, label: "trowel"}
  - {split: heldout, text: "could this be a spanner?", intent: verify, label: "spanner"}
  - {split: heldout, text: "do you think this is a funnel", intent: verify, label: "funnel"}
  - {split: heldout, text: "am i right that this is a tea strainer", intent: verify, label: "tea strainer"}
  - {split: heldout, text: "is it a toothbrush or not", intent: verify, label: "toothbrush"}
  - {split: heldout, text: "so that's a pumice stone?", intent: verify, label: "pumice stone"}
  - {split: heldout, text: "is this one a biro", intent: verify, label: "biro"}
  - {split: heldout, text: "is dis a dinosaur", intent: verify, label: "dinosaur"}
  - {split: heldout, text: "mister robot is this a ruler", intent: verify, label: "ruler"}
  - {split: heldout, text: "and is this the stapler?", intent: verify, label: "stapler"}
  - {split: heldout, text: "wouldn't you say this is a saucepan", intent: verify, label: "saucepan"}
  - {split: heldout, text: "that's the tape measure, isn't it?", intent: verify, label: "tape measure"}
  # --- correct (label = the right name)
  - {split: heldout, text: "no, it's a spatula", intent: correct, label: "spatula"}
  - {split: heldout, text: "nope that's a ladle", intent: correct, label: "ladle"}
  - {split: heldout, text: "wrong, it's the cheese grater", intent: correct, label: "cheese grater"}
  - {split: heldout, text: "no no no, it's a sieve", intent: correct, label: "sieve"}
  - {split: heldout, text: "not quite, it's a soup bowl", intent: correct, label: "soup bowl"}
  - {split: heldout, text: "that's not a cup, it's a vase", intent: correct, label: "vase"}
  - {split: heldout, text: "no silly, that's my lunchbox", intent: correct, label: "lunchbox"}
  - {split: heldout, text: "it is not pen, it is pencil", intent: correct, label: "pencil"}
  - {split: heldout, text: "no darling, that's a thimble", intent: correct, label: "thimble"}
  - {split: heldout, text: "close, but it's a tablespoon", intent: correct, label: "tablespoon"}
  - {split: heldout, text: "uh no it's a wrench", intent: correct, label: "wrench"}
  - {split: heldout, text: "no it's actually a hair brush", intent: correct, label: "hair brush"}
  - {split: heldout, text: "nah mate that's a socket set", intent: correct, label: "socket set"}
  - {split: heldout, text: "no, a whisk", intent: correct, label: "whisk"}
  - {split: heldout, text: "no it's a pot not a pan", intent: correct, label: "pot"}
  - {split: heldout, text: "wrong one, this is the blue marker", intent: correct, label: "blue marker"}
  - {split: heldout, text: "no that is the tv remote", intent: correct, label: "tv remote"}
  # --- deny
  - {split: heldout, text: "no", intent: deny, label: null}
  - {split: heldout, text: "nope", intent: deny, label: null}
  - {split: heldout, text: "that's wrong", intent: deny, label: null}
  - {split: heldout, text: "not at all", intent: deny, label: null}
  - {split: heldout, text: "no that's not it", intent: deny, label: null}
  - {split: heldout, text: "nuh uh", intent: deny, label: null}
  - {split: heldout, text: "afraid not", intent: deny, label: null}
  - {split: heldout, text: "no sorry you got it wrong", intent: deny, label: null}
  # --- confirm
  - {split: heldout, text: "yes", intent: confirm, label: null}
  - {split: heldout, text: "yep that's right", intent: confirm, label: null}
  - {split: heldout, text: "correct", intent: confirm, label: null}
  - {split: heldout, text: "exactly", intent: confirm, label: null}
  - {split: heldout, text: "you got it", intent: confirm, label: null}
  - {split: heldout, text: "spot on", intent: confirm, label: null}
  - {split: heldout, text: "uh huh", intent: confirm, label: null}
  - {split: heldout, text: "yes that's the one", intent: confirm, label: null}
  - {split: heldout, text: "that's right robot", intent: confirm, label: null}
  - {split: heldout, text: "yes yes very good", intent: confirm, label: null}
  # --- forget
  - {split: heldout, text: "forget the whisk", intent: forget, label: "whisk"}
  - {split: heldout, text: "please forget about the spatula", intent: forget, label: "spatula"}
  - {split: heldout, text: "delete the ladle from your memory", intent: forget, label: "ladle"}
  - {split: heldout, text: "you can forget the garlic press now", intent: forget, label: "garlic press"}
  - {split: heldout, text: "erase the tape measure", intent: forget, label: "tape measure"}
  - {split: heldout, text: "don't remember the hammer anymore", intent: forget, label: "hammer"}
  - {split: heldout, text: "remove the toothbrush please", intent: forget, label: "toothbrush"}
  - {split: heldout, text: "forget that one", intent: forget, label: null}
  - {split: heldout, text: "throw out what you know about the plunger", intent: forget, label: "plunger"}
  - {split: heldout, text: "never mind the thimble, just forget it", intent: forget, label: "thimble"}
  # --- rename (label = the new name)
  - {split: heldout, text: "call the spatula a turner instead", intent: rename, label: "turner"}
  - {split: heldout, text: "the cup should be called a beaker", intent: rename, label: "beaker"}
  - {split: heldout, text: "rename the teddy to mister snuggles", intent: rename, label: "mister snuggles"}
  - {split: heldout, text: "let's call the frog hoppy", intent: rename, label: "hoppy"}
  - {split: heldout, text: "change the name of the ladle to soup spoon", intent: rename, label: "soup spoon"}
  - {split: heldout, text: "the thing you call a pot is really a cauldron", intent: rename, label: "cauldron"}
  - {split: heldout, text: "actually the bin bag is called a rubbish bag", intent: rename, label: "rubbish bag"}
  - {split: heldout, text: "please rename hammer to mallet", intent: rename, label: "mallet"}
  - {split: heldout, text: "the sponge, call it scrubby from now on", intent: rename, label: "scrubby"}
  - {split: heldout, text: "from now on the thermos is the flask", intent: rename, label: "flask"}
  # --- undo
  - {split: heldout, text: "undo that", intent: undo, label: null}
  - {split: heldout, text: "take that back", intent: undo, label: null}
  - {split: heldout, text: "scratch that", intent: undo, label: null}
  - {split: heldout, text: "oops cancel that", intent: undo, label: null}
  - {split: heldout, text: "go back, that was a mistake", intent: undo, label: null}
  - {split: heldout, text: "undo the last one", intent: undo, label: null}
  - {split: heldout, text: "that was wrong, undo it", intent: undo, label: null}
  - {split: heldout, text: "reverse that please", intent: undo, label: null}
  # --- list
  - {split: heldout, text: "what do you know", intent: list, label: null}
  - {split: heldout, text: "what things have you learned", intent: list, label: null}
  - {split: heldout, text: "which objects do you know", intent: list, label: null}
  - {split: heldout, text: "tell me everything you know", intent: list, label: null}
  - {split: heldout, text: "what have i taught you so far", intent: list, label: null}
  - {split: heldout, text: "can you list the things you know", intent: list, label: null}
  - {split: heldout, text: "what's in your memory", intent: list, label: null}
  - {split: heldout, text: "so what do you know now", intent: list, label: null}
  # --- other
  - {split: heldout, text: "hello robot", intent: other, label: null}
  - {split: heldout, text: "thank you", intent: other, label: null}
  - {split: heldout, text: "ok", intent: other, label: null}
  - {split: heldout, text: "hang on a sec", intent: other, label: null}
  - {split: heldout, text: "let me find another one", intent: other, label: null}
  - {split: heldout, text: "i'll be right back", intent: other, label: null}
  - {split: heldout, text: "where did i put the other one", intent: other, label: null}
  - {split: heldout, text: "this is fun", intent: other, label: null}
  - {split: heldout, text: "bye for now", intent: other, label: null}
  - {split: heldout, text: "how are you today", intent: other, label: null}
  - {split: heldout, text: "can you hear me", intent: other, label: null}
  - {split: heldout, text: "sorry i dropped it", intent: other, label: null}
  - {split: heldout, text: "good morning", intent: other, label: null}
  - {split: heldout, text: "cheers", intent: other, label: null}
  - {split: heldout, text: "um let me think", intent: other, label: null}
