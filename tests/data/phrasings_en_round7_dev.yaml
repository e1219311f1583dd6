# Round 7's dev set of phrasings (the outside tester's findings, session 23), written as
# CLASSES before any change: for each finding, other sentences of the same shape. All `dev`;
# not trained on.
#
# First run, on the code of commit 9d1f455 (unchanged main): 11/42 (0.262). Two expectations
# were changed after that run, each marked where it is ("forget it", "meet my old pal, Teddy").
# After session 23's changes: 42/42 (on the set it was fixed on: a dev set, not a measure).
# Not trained on (train.MEASURED_SETS has "round7").
phrasings:
  # an appositive after a generic noun names the thing
  - {split: dev, text: "this is my new toy, a frog", intent: teach, label: frog}
  - {split: dev, text: "i have a new toy for you, a frog", intent: teach, label: frog}
  - {split: dev, text: "here's my favourite gadget, a whisk", intent: teach, label: whisk}
  - {split: dev, text: "this is a present from my aunt, a scarf", intent: teach, label: scarf}
  - {split: dev, text: "this is something new, a stapler", intent: teach, label: stapler}
  - {split: dev, text: "this is your new friend, Froggy", intent: teach, label: froggy}
  # "my" + a person noun + a proper name introduces a person, as "this is my daughter, Emma"
  # (chatter) does: first expected as teddy, changed after the chatter check.
  - {split: dev, text: "meet my old pal, Teddy", intent: other, label: null}
  # not names: comparisons, materials, places/clauses
  - {split: dev, text: "this is the same as before", intent: other, label: null}
  - {split: dev, text: "it's the same as the last one", intent: other, label: null}
  - {split: dev, text: "this is made of plastic", intent: other, label: null}
  - {split: dev, text: "it's made out of wood", intent: other, label: null}
  - {split: dev, text: "this is where I keep my keys", intent: other, label: null}
  - {split: dev, text: "this is where we put the spoons", intent: other, label: null}
  # a correction with "actually" first
  - {split: dev, text: "actually the pot is a bowl", intent: correct, label: bowl}
  - {split: dev, text: "actually the cup is a mug", intent: correct, label: mug}
  # "I said X but it's Y"
  - {split: dev, text: "sorry, I said cup but it is a glass", intent: correct, label: glass}
  - {split: dev, text: "I said cup but it's a glass", intent: correct, label: glass}
  - {split: dev, text: "i said spoon but it's really a fork", intent: correct, label: fork}
  - {split: dev, text: "I told you it was a pen but it's a pencil", intent: correct, label: pencil}
  # take-backs
  - {split: dev, text: "oh sorry, no, don't learn that", intent: deny, label: null, kind: undo}
  # "forget it" stays `dismiss` (stop waiting): after "what is it called?" it means never mind,
  # not "take back the last object"; see the report of session 23.
  - {split: dev, text: "forget it", intent: other, label: null, kind: dismiss}
  - {split: dev, text: "don't remember that", intent: deny, label: null, kind: undo}
  - {split: dev, text: "no, don't save that one", intent: deny, label: null, kind: undo}
  - {split: dev, text: "never mind, forget that", intent: deny, label: null, kind: undo}
  # acknowledgements, not denials
  - {split: dev, text: "no problem", intent: confirm, label: null}
  - {split: dev, text: "no worries", intent: confirm, label: null}
  - {split: dev, text: "no problem at all", intent: confirm, label: null}
  - {split: dev, text: "not a problem", intent: confirm, label: null}
  # renames
  - {split: dev, text: "rename bowl to planter", intent: correct, label: planter, kind: rename}
  - {split: dev, text: "rename the cup to mug", intent: correct, label: mug, kind: rename}
  # "this N is called X"
  - {split: dev, text: "this medicine is called rolaids", intent: teach, label: rolaids}
  - {split: dev, text: "this tool is called a spanner", intent: teach, label: spanner}
  # learner English
  - {split: dev, text: "how is called this", intent: query, label: null}
  - {split: dev, text: "how is called this thing", intent: query, label: null}
  - {split: dev, text: "this is tomato, yes?", intent: teach, label: tomato}
  - {split: dev, text: "this is a lemon, yes?", intent: teach, label: lemon}
  # "here is the other side": showing, not naming
  - {split: dev, text: "sure, here is the other side", intent: other, label: null}
  - {split: dev, text: "ok here's the back", intent: other, label: null}
  # appliances
  - {split: dev, text: "this is a juicer", intent: teach, label: juicer}
  - {split: dev, text: "this is a blender", intent: teach, label: blender}
  # disagreeing with the robot's guess
  - {split: dev, text: "yes it is a tomato, you are wrong", intent: correct, label: tomato}
  - {split: dev, text: "it is a pear, you're wrong", intent: correct, label: pear}
