# Issue 23's newcomer phrasings, written before any change for the issue by someone who did not
# read the grammar: the way a person who has never met the robot talks to it (indirect and
# elliptical questions, polite requests, non-native English, repairs, proper names, renames,
# softened denials and backchannels, forgetting and listing in other words, possessives,
# partitives and plurals). Expected labels are what the person means. Each entry is in the
# `dev` half (looked at while building the trained parser) or the `heldout` half (never looked
# at for tuning: the reported number). `kind` where the kind matters (undo, rename).
#
# First run, the grammar alone (before any change, session 21):
#   dev 31/79 (0.392), heldout 37/79 (0.468)
phrasings:
  # -- teaching, plain but unlike the templates ---------------------------------------------
  - {split: dev, text: "would you memorise this, it's a kettle", intent: teach, label: kettle}
  - {split: heldout, text: "could you memorize this one? it's called a whisk", intent: teach, label: whisk}
  - {split: dev, text: "please you remember, this is spoon", intent: teach, label: spoon}
  - {split: heldout, text: "please you learn this, it is a cup", intent: teach, label: cup}
  - {split: dev, text: "this thing name is stapler", intent: teach, label: stapler}
  - {split: heldout, text: "the name for this is colander", intent: teach, label: colander}
  - {split: dev, text: "we say it is a torch", intent: teach, label: torch}
  - {split: heldout, text: "in english this is called a ladle", intent: teach, label: ladle}
  - {split: dev, text: "this one, it's a lemon", intent: teach, label: lemon}
  - {split: heldout, text: "so this here, this is my wallet", intent: teach, label: wallet}
  - {split: dev, text: "I'd like you to learn that this is a toaster", intent: teach, label: toaster}
  - {split: heldout, text: "I would like you to remember this as a teapot", intent: teach, label: teapot}
  - {split: dev, text: "you can call this a mug", intent: teach, label: mug}
  - {split: heldout, text: "you may call it a jug", intent: teach, label: jug}
  - {split: dev, text: "remember this: scissors", intent: teach, label: scissors}
  - {split: heldout, text: "learn this please: a sponge", intent: teach, label: sponge}
  - {split: dev, text: "it's what we use as a pencil sharpener", intent: teach, label: pencil sharpener}
  - {split: heldout, text: "this one's a paperclip", intent: teach, label: paperclip}
  - {split: dev, text: "here, a banana for you", intent: teach, label: banana}
  - {split: heldout, text: "this is for you, it's an orange", intent: teach, label: orange}
  - {split: dev, text: "ok next. a pair of socks", intent: teach, label: pair of socks}
  - {split: heldout, text: "next one is a toothbrush", intent: teach, label: toothbrush}
  - {split: dev, text: "and the kettle", intent: teach, label: kettle}
  - {split: heldout, text: "and the frying pan", intent: teach, label: frying pan}
  - {split: dev, text: "this is what you'd call a rolling pin", intent: teach, label: rolling pin}
  - {split: heldout, text: "this would be what people call a thermos", intent: teach, label: thermos}
  - {split: dev, text: "that's called a screwdriver i think", intent: teach, label: screwdriver}
  - {split: heldout, text: "I believe this is a stapler", intent: teach, label: stapler}
  - {split: dev, text: "we have here a calculator", intent: teach, label: calculator}
  - {split: heldout, text: "here we got a hairbrush", intent: teach, label: hairbrush}
  - {split: dev, text: "this object is a remote", intent: teach, label: remote}
  - {split: heldout, text: "this item is a padlock", intent: teach, label: padlock}
  # -- proper names, reported speech ----------------------------------------------------------
  - {split: dev, text: "this is Quackers", intent: teach, label: quackers}
  - {split: heldout, text: "meet Mr Whiskers", intent: teach, label: mr whiskers}
  - {split: dev, text: "his name is Rex", intent: teach, label: rex}
  - {split: heldout, text: "her name is Dolly", intent: teach, label: dolly}
  - {split: dev, text: "my son calls it a gizmo", intent: teach, label: gizmo}
  - {split: heldout, text: "my daughter calls this Mr Snuggles", intent: teach, label: mr snuggles}
  - {split: dev, text: "we named him Bobo", intent: teach, label: bobo}
  - {split: heldout, text: "the kids named it Fluffy", intent: teach, label: fluffy}
  - {split: dev, text: "everybody calls this one the thingamajig", intent: teach, label: thingamajig}
  - {split: heldout, text: "my wife calls it the doodad", intent: teach, label: doodad}
  # -- possessives, partitives, plurals -------------------------------------------------------
  - {split: dev, text: "this is my mum's teapot", intent: teach, label: teapot}
  - {split: heldout, text: "that's my brother's football", intent: teach, label: football}
  - {split: dev, text: "this is the cup of my father", intent: teach, label: cup}
  - {split: heldout, text: "it's the hat of my grandad", intent: teach, label: hat}
  - {split: dev, text: "these are apples", intent: teach, label: apples}
  - {split: heldout, text: "those are my keys", intent: teach, label: keys}
  - {split: dev, text: "it is one of my shoes", intent: teach, label: shoe}
  - {split: heldout, text: "this is one of our plates", intent: teach, label: plate}
  - {split: dev, text: "a piece of cake", intent: teach, label: piece of cake}
  - {split: heldout, text: "this is a bar of soap", intent: teach, label: bar of soap}
  - {split: dev, text: "this is Anna's phone", intent: teach, label: phone}
  - {split: heldout, text: "that's Peter's umbrella", intent: teach, label: umbrella}
  # -- repairs --------------------------------------------------------------------------------
  - {split: dev, text: "this is a cup, I mean a glass", intent: teach, label: glass}
  - {split: heldout, text: "this is a spoon, I mean a fork", intent: teach, label: fork}
  - {split: dev, text: "it's a plate no wait a bowl", intent: teach, label: bowl}
  - {split: heldout, text: "that's a pen no wait it's a pencil", intent: teach, label: pencil}
  - {split: dev, text: "this is an onion. actually, a shallot", intent: teach, label: shallot}
  - {split: heldout, text: "it's a lime, actually no, a lemon", intent: teach, label: lemon}
  - {split: dev, text: "this is a jar, sorry, a vase", intent: teach, label: vase}
  - {split: heldout, text: "a mug, sorry, a cup", intent: teach, label: cup}
  - {split: dev, text: "this is a kettle. an old one, mind you", intent: teach, label: kettle}
  - {split: heldout, text: "this is a lamp. a very old one", intent: teach, label: lamp}
  - {split: dev, text: "that's a hammer, a big one", intent: teach, label: hammer}
  - {split: heldout, text: "this is a teddy, my favourite one", intent: teach, label: teddy}
  - {split: dev, text: "no, really it's called a duck", intent: correct, label: duck}
  - {split: heldout, text: "no, honestly, it's a goose", intent: correct, label: goose}
  - {split: dev, text: "no no, I mean it's a saucer", intent: correct, label: saucer}
  - {split: heldout, text: "not a cup, I mean a mug", intent: correct, label: mug}
  - {split: dev, text: "it's a ball, or rather a balloon", intent: teach, label: balloon}
  - {split: heldout, text: "this is a pot, well, a pan really", intent: teach, label: pan}
  # -- undo in other words --------------------------------------------------------------------
  - {split: dev, text: "cancel that", intent: deny, label: null, kind: undo}
  - {split: heldout, text: "cancel that please", intent: deny, label: null, kind: undo}
  - {split: dev, text: "scrap that", intent: deny, label: null, kind: undo}
  - {split: heldout, text: "oops, take that back", intent: deny, label: null, kind: undo}
  - {split: dev, text: "forget what I just told you", intent: deny, label: null, kind: undo}
  - {split: heldout, text: "ignore that last one", intent: deny, label: null, kind: undo}
  # -- corrections and renames ----------------------------------------------------------------
  - {split: dev, text: "no that's not right, it's a peach", intent: correct, label: peach}
  - {split: heldout, text: "nope, that one is a plum", intent: correct, label: plum}
  - {split: dev, text: "wrong, it's a pear", intent: correct, label: pear}
  - {split: heldout, text: "not quite, it's a nectarine", intent: correct, label: nectarine}
  - {split: dev, text: "from today on the duck is called Quackers", intent: correct, label: quackers, kind: rename}
  - {split: heldout, text: "from now on the cat is called Tom", intent: correct, label: tom, kind: rename}
  - {split: dev, text: "let's call the bear Teddy", intent: correct, label: teddy, kind: rename}
  - {split: heldout, text: "let's rename the mug to cuppy", intent: correct, label: cuppy, kind: rename}
  - {split: dev, text: "I want the jar to be called vase", intent: correct, label: vase, kind: rename}
  - {split: heldout, text: "please call the bottle Flasky from now", intent: correct, label: flasky, kind: rename}
  - {split: dev, text: "you mixed them up, that's the kettle", intent: correct, label: kettle}
  - {split: heldout, text: "you got them mixed up, this is the teapot", intent: correct, label: teapot}
  # -- queries --------------------------------------------------------------------------------
  - {split: dev, text: "how about from the back?", intent: query, label: null}
  - {split: heldout, text: "and from this side?", intent: query, label: null}
  - {split: dev, text: "any idea what I've got here?", intent: query, label: null}
  - {split: heldout, text: "any guess what I'm holding?", intent: query, label: null}
  - {split: dev, text: "do you know this?", intent: query, label: null}
  - {split: heldout, text: "you know what it is?", intent: query, label: null}
  - {split: dev, text: "what this is?", intent: query, label: null}
  - {split: heldout, text: "what is name of this?", intent: query, label: null}
  - {split: dev, text: "which thing is this", intent: query, label: null}
  - {split: heldout, text: "how do you call this?", intent: query, label: null}
  - {split: dev, text: "so what have we here?", intent: query, label: null}
  - {split: heldout, text: "can you say what this is", intent: query, label: null}
  - {split: dev, text: "tell me its name", intent: query, label: null}
  - {split: heldout, text: "what's its name?", intent: query, label: null}
  - {split: dev, text: "recognise it?", intent: query, label: null}
  - {split: heldout, text: "remember this one?", intent: query, label: null}
  # -- verify ---------------------------------------------------------------------------------
  - {split: dev, text: "this isn't the kettle, is it?", intent: verify, label: kettle}
  - {split: heldout, text: "that's not the teapot, is it?", intent: verify, label: teapot}
  - {split: dev, text: "is that the mug?", intent: verify, label: mug}
  - {split: heldout, text: "would this be a whisk?", intent: verify, label: whisk}
  - {split: dev, text: "a lemon, right?", intent: verify, label: lemon}
  - {split: heldout, text: "a kettle, yes?", intent: verify, label: kettle}
  - {split: dev, text: "is this maybe the toy car?", intent: verify, label: toy car}
  - {split: heldout, text: "you think it is a bottle?", intent: verify, label: bottle}
  # -- confirm / deny, softened and backchannels ----------------------------------------------
  - {split: dev, text: "mm-hm", intent: confirm, label: null}
  - {split: heldout, text: "uh-huh", intent: confirm, label: null}
  - {split: dev, text: "yes that's it", intent: confirm, label: null}
  - {split: heldout, text: "yep, you got it right", intent: confirm, label: null}
  - {split: dev, text: "that's the one", intent: confirm, label: null}
  - {split: heldout, text: "spot on, robot", intent: confirm, label: null}
  - {split: dev, text: "not exactly,", intent: deny, label: null}
  - {split: heldout, text: "not really, no", intent: deny, label: null}
  - {split: dev, text: "I don't think so", intent: deny, label: null}
  - {split: heldout, text: "hmm, I'm afraid not", intent: deny, label: null}
  - {split: dev, text: "nope, wrong one", intent: deny, label: null}
  - {split: heldout, text: "no, that's not it", intent: deny, label: null}
  # -- forget in other words ------------------------------------------------------------------
  - {split: dev, text: "wipe the kettle from your memory", intent: forget, label: kettle}
  - {split: heldout, text: "please erase the teapot from memory", intent: forget, label: teapot}
  - {split: dev, text: "you don't need to know the mug anymore", intent: forget, label: mug}
  - {split: heldout, text: "get rid of the spoon", intent: forget, label: spoon}
  - {split: dev, text: "throw away what you know about the cup", intent: forget, label: cup}
  - {split: heldout, text: "stop knowing the bottle please", intent: forget, label: bottle}
  - {split: dev, text: "no need to remember the lamp", intent: forget, label: lamp}
  - {split: heldout, text: "you can forget about the jar now", intent: forget, label: jar}
  # -- list in other words --------------------------------------------------------------------
  - {split: dev, text: "what can you recognise?", intent: list, label: null}
  - {split: heldout, text: "which things can you recognize now?", intent: list, label: null}
  - {split: dev, text: "what have you learnt till now?", intent: list, label: null}
  - {split: heldout, text: "tell me all the things you know", intent: list, label: null}
  - {split: dev, text: "how many things did you learn?", intent: list, label: null}
  - {split: heldout, text: "what objects are known to you?", intent: list, label: null}
  - {split: dev, text: "what's in your head so far?", intent: list, label: null}
  - {split: heldout, text: "show me what you learned", intent: list, label: null}
  # -- other: chatter shaped a bit like teaching, greetings, thanks ---------------------------
  - {split: dev, text: "that's my neighbour at the window", intent: other, label: null}
  - {split: heldout, text: "that's my sister on the phone", intent: other, label: null}
  - {split: dev, text: "it's nearly ten", intent: other, label: null}
  - {split: heldout, text: "it's almost lunch time", intent: other, label: null}
  - {split: dev, text: "it's a long story", intent: other, label: null}
  - {split: heldout, text: "that's a different story", intent: other, label: null}
  - {split: dev, text: "good morning robot, how are you today?", intent: other, label: null}
  - {split: heldout, text: "hello again, my friend", intent: other, label: null}
  - {split: dev, text: "thanks a bunch", intent: other, label: null}
  - {split: heldout, text: "thank you, that was helpful", intent: other, label: null}
  - {split: dev, text: "let me think for a second", intent: other, label: null}
  - {split: heldout, text: "give me a moment", intent: other, label: null}
  - {split: dev, text: "wait a minute, I have to find it", intent: other, label: null}
  - {split: heldout, text: "hold on, where did I put it", intent: other, label: null}
  - {split: dev, text: "is it my turn now?", intent: other, label: null}
  - {split: heldout, text: "are you listening?", intent: other, label: null}
