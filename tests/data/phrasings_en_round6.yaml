# Round 6 of the newcomer phrasings (issue 23, session 22), written before any change of this
# session by someone who had not read the grammar, the paraphrase bank or the older sets' failures:
# how a person who never met the robot talks to it. Teach, query, verify, correct and deny,
# confirm, forget, rename, undo and list, said in non-native English, indirectly and
# elliptically, with repairs ("X, I mean Y", "no wait", "actually"), afterthoughts, proper names,
# possessives, partitives and plurals, politeness, fillers ("um", "uh"), and as a recogniser
# writes them (lower case, no punctuation). Expected labels are what the person means, by the
# one name policy of docs/dialogue.md. Every entry is `heldout`: never looked at for tuning
# (development used the older sets and `phrasings_en_round6_dev.yaml`), and never trained on
# (dialogue/train.py skips it).
#
# First run, before any change of session 22 (commit 1b1ee6f, grammar + trained parser):
#   88/102 (0.863) intent, name and kind right
phrasings:
  # -- teaching: fillers, politeness, non-native, no punctuation -------------------------------
  - {split: heldout, text: "um this is a uh colander", intent: teach, label: colander}
  - {split: heldout, text: "ok so this one here is called a spatula", intent: teach, label: spatula}
  - {split: heldout, text: "can you learn this it's a cheese grater", intent: teach, label: cheese grater}
  - {split: heldout, text: "please remember these are my reading glasses", intent: teach, label: reading glasses}
  - {split: heldout, text: "i want to teach you something this is a corkscrew", intent: teach, label: corkscrew}
  - {split: heldout, text: "look robot a hairdryer", intent: teach, label: hairdryer}
  - {split: heldout, text: "this is call a teapot", intent: teach, label: teapot}
  - {split: heldout, text: "this name is hammer", intent: teach, label: hammer}
  - {split: heldout, text: "it name is ladle", intent: teach, label: ladle}
  - {split: heldout, text: "you must learn this: tin opener", intent: teach, label: tin opener}
  - {split: heldout, text: "i show you a pen", intent: teach, label: pen}
  - {split: heldout, text: "now this a candle", intent: teach, label: candle}
  - {split: heldout, text: "it is pepper mill", intent: teach, label: pepper mill}
  - {split: heldout, text: "I would be grateful if you could remember this as a thermos", intent: teach, label: thermos}
  - {split: heldout, text: "kindly note that this is an eraser", intent: teach, label: eraser}
  - {split: heldout, text: "and this one's a ruler", intent: teach, label: ruler}
  - {split: heldout, text: "and the scissors", intent: teach, label: scissors}
  - {split: heldout, text: "next: a measuring tape", intent: teach, label: measuring tape}
  - {split: heldout, text: "this is a, um, a whisk", intent: teach, label: whisk}
  - {split: heldout, text: "uh so yeah this is my water bottle", intent: teach, label: water bottle}
  # -- possessives, partitives, plurals -------------------------------------------------------
  - {split: heldout, text: "this is my sister's hairbrush", intent: teach, label: hairbrush}
  - {split: heldout, text: "that's john's wallet", intent: teach, label: wallet}
  - {split: heldout, text: "this is one of the forks", intent: teach, label: fork}
  - {split: heldout, text: "these are my slippers", intent: teach, label: slippers}
  - {split: heldout, text: "a bag of rice", intent: teach, label: bag of rice}
  - {split: heldout, text: "this is a jar of honey", intent: teach, label: jar of honey}
  - {split: heldout, text: "it's the remote of the telly", intent: teach, label: remote}
  - {split: heldout, text: "here's one of my grandpa's pipes", intent: teach, label: pipe}
  # -- proper names and reported speech -------------------------------------------------------
  - {split: heldout, text: "this is Mrs Potts", intent: teach, label: mrs potts}
  - {split: heldout, text: "we call him Mr Fuzzy", intent: teach, label: mr fuzzy}
  - {split: heldout, text: "this little guy is called Pip", intent: teach, label: pip}
  - {split: heldout, text: "my grandson calls this one Robo", intent: teach, label: robo}
  - {split: heldout, text: "meet bella", intent: teach, label: bella}
  - {split: heldout, text: "his name's Captain Hook", intent: teach, label: captain hook}
  # -- repairs and afterthoughts --------------------------------------------------------------
  - {split: heldout, text: "this is a spoon, I mean a fork", intent: teach, label: fork}
  - {split: heldout, text: "it's a mug no wait a cup", intent: teach, label: cup}
  - {split: heldout, text: "this is a lime. actually, a lemon", intent: teach, label: lemon}
  - {split: heldout, text: "it's a kettle uh i mean a teapot", intent: teach, label: teapot}
  - {split: heldout, text: "this is a torch, a really bright one", intent: teach, label: torch}
  - {split: heldout, text: "that's a notebook. my favourite one", intent: teach, label: notebook}
  - {split: heldout, text: "this is a plate sorry a saucer", intent: teach, label: saucer}
  - {split: heldout, text: "is this a pear, I mean a quince?", intent: verify, label: quince}
  # -- queries: indirect, elliptical ----------------------------------------------------------
  - {split: heldout, text: "what do you call this", intent: query, label: null}
  - {split: heldout, text: "um what's that", intent: query, label: null}
  - {split: heldout, text: "do you know what this thing is", intent: query, label: null}
  - {split: heldout, text: "can you tell me what i am holding", intent: query, label: null}
  - {split: heldout, text: "and this one?", intent: query, label: null}
  - {split: heldout, text: "what is the name of this", intent: query, label: null}
  - {split: heldout, text: "how you call this thing", intent: query, label: null}
  - {split: heldout, text: "you know it?", intent: query, label: null}
  - {split: heldout, text: "what would you say this is", intent: query, label: null}
  - {split: heldout, text: "have a guess what this is", intent: query, label: null}
  # -- verify ---------------------------------------------------------------------------------
  - {split: heldout, text: "is this the stapler", intent: verify, label: stapler}
  - {split: heldout, text: "this is a mango, no?", intent: verify, label: mango}
  - {split: heldout, text: "would this be the remote", intent: verify, label: remote}
  - {split: heldout, text: "isn't this my phone", intent: verify, label: phone}
  - {split: heldout, text: "you think it's a plum?", intent: verify, label: plum}
  - {split: heldout, text: "that's the blue cup right", intent: verify, label: blue cup}
  # -- corrections and denials ----------------------------------------------------------------
  - {split: heldout, text: "no it's a spoon", intent: correct, label: spoon}
  - {split: heldout, text: "nope that's a fork", intent: correct, label: fork}
  - {split: heldout, text: "wrong, this is the lid", intent: correct, label: lid}
  - {split: heldout, text: "no no no, it's a bottle", intent: correct, label: bottle}
  - {split: heldout, text: "not a cup, a glass", intent: correct, label: glass}
  - {split: heldout, text: "it's not a cup, it's a mug", intent: correct, label: mug}
  - {split: heldout, text: "actually that's a jug", intent: correct, label: jug}
  - {split: heldout, text: "you swapped them, this one is the kettle", intent: correct, label: kettle, kind: swap}
  - {split: heldout, text: "that's not right", intent: deny, label: null}
  - {split: heldout, text: "no, that's wrong", intent: deny, label: null}
  - {split: heldout, text: "not really", intent: deny, label: null}
  - {split: heldout, text: "hmm no", intent: deny, label: null}
  - {split: heldout, text: "nah", intent: deny, label: null}
  - {split: heldout, text: "you got it wrong", intent: deny, label: null}
  - {split: heldout, text: "you've got those two the wrong way round", intent: deny, label: null, kind: mixed_up}
  # -- confirm --------------------------------------------------------------------------------
  - {split: heldout, text: "yep that's right", intent: confirm, label: null}
  - {split: heldout, text: "uh huh", intent: confirm, label: null}
  - {split: heldout, text: "correct", intent: confirm, label: null}
  - {split: heldout, text: "exactly", intent: confirm, label: null}
  - {split: heldout, text: "you got it", intent: confirm, label: null}
  - {split: heldout, text: "yes well done", intent: confirm, label: null}
  - {split: heldout, text: "spot on", intent: confirm, label: null}
  # -- forget ---------------------------------------------------------------------------------
  - {split: heldout, text: "forget about the stapler", intent: forget, label: stapler}
  - {split: heldout, text: "please delete the mug", intent: forget, label: mug}
  - {split: heldout, text: "erase the kettle from your memory", intent: forget, label: kettle}
  - {split: heldout, text: "i don't want you to remember the spoon any more", intent: forget, label: spoon}
  - {split: heldout, text: "remove the red cup", intent: forget, label: red cup}
  # -- rename ---------------------------------------------------------------------------------
  - {split: heldout, text: "the teddy's name is now Bruno", intent: correct, label: bruno, kind: rename}
  - {split: heldout, text: "rename the mug to coffee cup", intent: correct, label: coffee cup, kind: rename}
  - {split: heldout, text: "from now on call the cat Tiger", intent: correct, label: tiger, kind: rename}
  - {split: heldout, text: "the jar should be called pot", intent: correct, label: pot, kind: rename}
  # -- undo -----------------------------------------------------------------------------------
  - {split: heldout, text: "undo that", intent: deny, label: null, kind: undo}
  - {split: heldout, text: "never mind that last one", intent: deny, label: null, kind: undo}
  - {split: heldout, text: "no, forget that last thing", intent: deny, label: null, kind: undo}
  # -- list -----------------------------------------------------------------------------------
  - {split: heldout, text: "which objects do you know", intent: list, label: null}
  - {split: heldout, text: "tell me everything you learned", intent: list, label: null}
  - {split: heldout, text: "what have i taught you so far", intent: list, label: null}
  - {split: heldout, text: "how many things do you know", intent: list, label: null}
  - {split: heldout, text: "list your objects please", intent: list, label: null}
  # -- other ----------------------------------------------------------------------------------
  - {split: heldout, text: "hello there", intent: other, label: null}
  - {split: heldout, text: "thank you very much", intent: other, label: null}
  - {split: heldout, text: "sorry, give me a moment", intent: other, label: null}
  - {split: heldout, text: "hang on", intent: other, label: null}
  - {split: heldout, text: "this is taking forever", intent: other, label: null}
