# A second dev batch for issue 23 (session 21), written after the first dev half was fixed and
# before looking at any held-out failure: more newcomer phrasings of the same classes, to find
# what the trained parser still misses without tuning on the held-out half. All `dev`.
#
# First run, on the grammar plus the trained parser as they stood after the first dev half:
#   31/40 (0.775)
phrasings:
  - {split: dev, text: "could you please keep in mind that this is a grater", intent: teach, label: grater}
  - {split: dev, text: "try to remember this one, it's a ladle", intent: teach, label: ladle}
  - {split: dev, text: "this one we call a spatula", intent: teach, label: spatula}
  - {split: dev, text: "the word for this is funnel", intent: teach, label: funnel}
  - {split: dev, text: "it is called in english a corkscrew", intent: teach, label: corkscrew}
  - {split: dev, text: "this one name is whistle", intent: teach, label: whistle}
  - {split: dev, text: "you look at a thermometer now", intent: teach, label: thermometer}
  - {split: dev, text: "I'm showing you my headphones", intent: teach, label: headphones}
  - {split: dev, text: "here's my grandma's brooch", intent: teach, label: brooch}
  - {split: dev, text: "that's the lid of the pot", intent: teach, label: lid of the pot}
  - {split: dev, text: "these are two of my marbles", intent: teach, label: marble}
  - {split: dev, text: "a box of matches", intent: teach, label: box of matches}
  - {split: dev, text: "the dog is called Biscuit", intent: correct, label: biscuit, kind: rename}
  - {split: dev, text: "meet Captain Fluff", intent: teach, label: captain fluff}
  - {split: dev, text: "everyone at home calls it the wobbler", intent: teach, label: wobbler}
  - {split: dev, text: "it's a plug, I mean a socket", intent: teach, label: socket}
  - {split: dev, text: "this is a brush, no, a comb", intent: teach, label: comb}
  - {split: dev, text: "it's an eraser, well, a rubber really", intent: teach, label: rubber}
  - {split: dev, text: "not the glass, the jug", intent: correct, label: jug}
  - {split: dev, text: "no, that's a candle actually", intent: correct, label: candle}
  - {split: dev, text: "undo the last thing please", intent: deny, label: null, kind: undo}
  - {split: dev, text: "forget what I just taught you", intent: deny, label: null, kind: undo}
  - {split: dev, text: "please wipe out the candle", intent: forget, label: candle}
  - {split: dev, text: "don't remember the spoon any more", intent: forget, label: spoon}
  - {split: dev, text: "what is this object here?", intent: query, label: null}
  - {split: dev, text: "and this one from above?", intent: query, label: null}
  - {split: dev, text: "do you still know what this is?", intent: query, label: null}
  - {split: dev, text: "what's the name of it?", intent: query, label: null}
  - {split: dev, text: "this must be the ladle, right?", intent: verify, label: ladle}
  - {split: dev, text: "isn't this the funnel?", intent: verify, label: funnel}
  - {split: dev, text: "yes, correct", intent: confirm, label: null}
  - {split: dev, text: "exactly that", intent: confirm, label: null}
  - {split: dev, text: "nah, not that", intent: deny, label: null}
  - {split: dev, text: "no, wrong guess", intent: deny, label: null}
  - {split: dev, text: "what are all the things you know?", intent: list, label: null}
  - {split: dev, text: "which objects did you learn today?", intent: list, label: null}
  - {split: dev, text: "that's my cousin in the photo", intent: other, label: null}
  - {split: dev, text: "it's ten past four", intent: other, label: null}
  - {split: dev, text: "sorry, I'm a bit slow today", intent: other, label: null}
  - {split: dev, text: "see you tomorrow robot", intent: other, label: null}
