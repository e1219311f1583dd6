# A new user's phrasings, batch D, written by the lead in session 18 before any change for
# them (not looking at the grammar). First run: 42/46; then fixed: "here we have", "i call
# this", "wrong one" as a denial, "what things do you know about". Left: "i call this my lucky
# coin" is asked back (WordNet files coin under possession). The file now guards against
# regressions; its chatter lines are in chatter_en.yaml (18/20 safe at first run: "this is my
# kitchen" now asked back, a room or a building is a place; "this is a good robot" still teaches).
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
