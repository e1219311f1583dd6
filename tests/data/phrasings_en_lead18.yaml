# A new user's phrasings, batch D, written by the lead in session 18 before any change for
# them (not looking at the grammar). First run: 42/46; then fixed: "here we have", "i call
# this", "wrong one" as a denial, "what things do you know about". Left: "i call this my lucky
# coin" is asked back (WordNet files coin under possession). The file now guards against
# regressions; its chatter lines are in chatter_en.yaml (18/20 safe at first run: "this is my
# kitchen" now asked back, a room is a place; "this is a good robot" still teaches).
# Batch E (the last 30): the same intents written as Whisper writes them (capitals, full stops,
# "Um,", "Okay."), 30/30 on first run.
phrasings:
  - {text: "okay robot, this is a coffee mug", intent: teach, label: coffee mug}
  - {text: "so this here is my phone charger", intent: teach, label: phone charger}
  - {text: "this is what we call a spatula", intent: teach, label: spatula}
  - {text: "the thing I'm holding is a calculator", intent: teach, label: calculator}
  - {text: "i want you to learn this, it's a frying pan", intent: teach, label: frying pan}
  - {text: "let me show you a pineapple", intent: teach, label: pineapple}
  - {text: "this guy is a plush penguin", intent: teach, label: plush penguin}
  - {text: "that over there is a lamp", intent: teach, label: lamp}
  - {text: "these are headphones", intent: teach, label: headphones}
  - {text: "here we have a cutting board", intent: teach, label: cutting board}
  - {text: "now this is a paint brush", intent: teach, label: paint brush}
  - {text: "ok and this one is a glue stick", intent: teach, label: glue stick}
  - {text: "i call this my lucky coin", intent: teach, label: lucky coin}
  - {text: "this is an avocado.", intent: teach, label: avocado}
  - {text: "This Is A Salt Shaker", intent: teach, label: salt shaker}
  - {text: "hmm what's this one", intent: query, label: null}
  - {text: "robot, what is this object?", intent: query, label: null}
  - {text: "tell me what this is", intent: query, label: null}
  - {text: "can you recognize this?", intent: query, label: null}
  - {text: "and what about this one?", intent: query, label: null}
  - {text: "do you remember what this is called?", intent: query, label: null}
  - {text: "what would you call this thing", intent: query, label: null}
  - {text: "is it a pencil case?", intent: verify, label: pencil case}
  - {text: "would you say this is a bowl?", intent: verify, label: bowl}
  - {text: "is this the remote?", intent: verify, label: remote}
  - {text: "that's a sponge, right?", intent: verify, label: sponge}
  - {text: "no, that's the blender", intent: correct, label: blender}
  - {text: "not quite, it's a kettle", intent: correct, label: kettle}
  - {text: "no it is actually a thermos", intent: correct, label: thermos}
  - {text: "nah that's a water jug", intent: correct, label: water jug}
  - {text: "that's not a cup, that's a vase", intent: correct, label: vase}
  - {text: "wrong one, this is the sugar bowl", intent: correct, label: sugar bowl}
  - {text: "yeah", intent: confirm, label: null}
  - {text: "yep that's it", intent: confirm, label: null}
  - {text: "correct", intent: confirm, label: null}
  - {text: "exactly", intent: confirm, label: null}
  - {text: "nope", intent: deny, label: null}
  - {text: "no that's wrong", intent: deny, label: null}
  - {text: "not really", intent: deny, label: null}
  - {text: "forget about the kettle", intent: forget, label: kettle}
  - {text: "can you forget the banana please", intent: forget, label: banana}
  - {text: "remove the glue stick from your memory", intent: forget, label: glue stick}
  - {text: "what things do you know about?", intent: list, label: null}
  - {text: "list everything you know", intent: list, label: null}
  - {text: "which objects have i shown you", intent: list, label: null}
  - {text: "how many objects do you know?", intent: list, label: null}
  - {text: "Okay. This is a coffee grinder.", intent: teach, label: coffee grinder}
  - {text: "Um, this is a lunch box.", intent: teach, label: lunch box}
  - {text: "This is a, uh, garlic press.", intent: teach, label: garlic press}
  - {text: "So, this is my water bottle.", intent: teach, label: water bottle}
  - {text: "This is the TV remote.", intent: teach, label: tv remote}
  - {text: "This is a tape measure. Okay?", intent: teach, label: tape measure}
  - {text: "Right, so this one is a pepper mill.", intent: teach, label: pepper mill}
  - {text: "Alright. And this is a toothbrush.", intent: teach, label: toothbrush}
  - {text: "What is this?", intent: query, label: null}
  - {text: "Okay, what is this one?", intent: query, label: null}
  - {text: "And what about this?", intent: query, label: null}
  - {text: "Do you know what this is?", intent: query, label: null}
  - {text: "Is this a mug?", intent: verify, label: mug}
  - {text: "Is this the stapler?", intent: verify, label: stapler}
  - {text: "No, it's a bowl.", intent: correct, label: bowl}
  - {text: "No. It's a bowl.", intent: correct, label: bowl}
  - {text: "No, no. That's a whisk.", intent: correct, label: whisk}
  - {text: "Nope. It's actually a ladle.", intent: correct, label: ladle}
  - {text: "Yes.", intent: confirm, label: null}
  - {text: "Yes, that's right.", intent: confirm, label: null}
  - {text: "Yeah, exactly.", intent: confirm, label: null}
  - {text: "No.", intent: deny, label: null}
  - {text: "No, that's not right.", intent: deny, label: null}
  - {text: "Forget the whisk.", intent: forget, label: whisk}
  - {text: "Please forget the lunch box.", intent: forget, label: lunch box}
  - {text: "What do you know?", intent: list, label: null}
  - {text: "What objects do you know?", intent: list, label: null}
  - {text: "Thank you.", intent: other, label: null}
  - {text: "Hello there.", intent: other, label: null}
  - {text: "This is a pen. This is a pen.", intent: teach, label: pen}
