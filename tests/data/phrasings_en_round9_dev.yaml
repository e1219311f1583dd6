# Round 9's dev batch of phrasings (session 24, branch parser3), written before any change:
# teaches that look like round 9's chatter classes (an adjective and a thing, a part, a
# device, a person noun that is a thing), so that a chatter rule may not cost a teach; and
# the known gaps as classes (a backchannel "uh huh", an undo said with "forget", a negative
# question without a question mark, mass nouns). All `dev`; not trained on
# (train.MEASURED_SETS has "round9").
#
# First run, on the unchanged code (9102977, grammar + trained parser): 45/53 (0.849).
phrasings:
  # an adjective and a thing: still teaches
  - {split: dev, text: "this is a chocolate cookie", intent: teach, label: chocolate cookie}
  - {split: dev, text: "this is a baked potato", intent: teach, label: baked potato}
  - {split: dev, text: "this is a red pepper", intent: teach, label: red pepper}
  - {split: dev, text: "it's a sharp knife", intent: teach, label: sharp knife}
  - {split: dev, text: "that's a tall glass", intent: teach, label: tall glass}
  - {split: dev, text: "this is a hot water bottle", intent: teach, label: hot water bottle}
  - {split: dev, text: "this is a golden ring", intent: teach, label: golden ring}
  - {split: dev, text: "it's a soft toy", intent: teach, label: soft toy}
  - {split: dev, text: "this is a cheap pen", intent: teach, label: cheap pen}
  - {split: dev, text: "this is a white candle", intent: teach, label: white candle}
  - {split: dev, text: "this is a big spoon", intent: teach, label: big spoon}
  - {split: dev, text: "this is my smart watch", intent: teach, label: smart watch}
  - {split: dev, text: "here is a hard hat", intent: teach, label: hard hat}
  - {split: dev, text: "this is a rough stone", intent: teach, label: rough stone}
  - {split: dev, text: "this is a nut", intent: teach, label: nut}
  - {split: dev, text: "this is a star", intent: teach, label: star}
  - {split: dev, text: "this is an apple", intent: teach, label: apple}
  - {split: dev, text: "this is a gem", intent: teach, label: gem}
  # devices that ring or beep, shown and named
  - {split: dev, text: "this is the oven timer", intent: teach, label: oven timer}
  - {split: dev, text: "this is my phone", intent: teach, label: phone}
  - {split: dev, text: "this is a doorbell", intent: teach, label: doorbell}
  - {split: dev, text: "this is the kettle", intent: teach, label: kettle}
  - {split: dev, text: "that's an alarm clock", intent: teach, label: alarm clock}
  - {split: dev, text: "this is my smoke alarm", intent: teach, label: smoke alarm}
  # parts and toys of people
  - {split: dev, text: "this is the lid", intent: teach, label: lid}
  - {split: dev, text: "this is a toy soldier", intent: teach, label: toy soldier}
  - {split: dev, text: "this is my teddy", intent: teach, label: teddy}
  - {split: dev, text: "this is a tin of beans", intent: teach, label: tin of beans}
  - {split: dev, text: "this is Dave", intent: teach, label: dave}
  - {split: dev, text: "this is my robot, Robbie", intent: teach, label: robbie}
  # mass nouns
  - {split: dev, text: "this is some rice", intent: teach, label: rice}
  - {split: dev, text: "this is water", intent: teach, label: water}
  - {split: dev, text: "that's sand", intent: teach, label: sand}
  - {split: dev, text: "it's flour", intent: teach, label: flour}
  - {split: dev, text: "here is some sugar", intent: teach, label: sugar}
  - {split: dev, text: "this is butter", intent: teach, label: butter}
  - {split: dev, text: "this is some milk", intent: teach, label: milk}
  # a backchannel is a yes
  - {split: dev, text: "uh huh", intent: confirm, label: null}
  - {split: dev, text: "uh-huh", intent: confirm, label: null}
  - {split: dev, text: "mm hmm", intent: confirm, label: null}
  - {split: dev, text: "uh huh, that's right", intent: confirm, label: null}
  - {split: dev, text: "yeah uh huh", intent: confirm, label: null}
  # an undo said with "forget"
  - {split: dev, text: "no, forget that last thing", intent: deny, label: null, kind: undo}
  - {split: dev, text: "no forget the last one", intent: deny, label: null, kind: undo}
  - {split: dev, text: "forget what I just said", intent: deny, label: null, kind: undo}
  - {split: dev, text: "no, forget the last thing I told you", intent: deny, label: null, kind: undo}
  - {split: dev, text: "forget the cup", intent: forget, label: cup}
  - {split: dev, text: "forget it", intent: other, label: null, kind: dismiss}
  # a negative question without a question mark
  - {split: dev, text: "isn't this my phone", intent: verify, label: phone}
  - {split: dev, text: "isn't that a spoon", intent: verify, label: spoon}
  - {split: dev, text: "aren't these my keys", intent: verify, label: keys}
  - {split: dev, text: "is this not the remote", intent: verify, label: remote}
  - {split: dev, text: "isn't it a whisk", intent: verify, label: whisk}
