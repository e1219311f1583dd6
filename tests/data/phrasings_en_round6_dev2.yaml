# Round 6's second dev batch of phrasings (issue 23, session 22), written after the first dev
# batch was fixed and without looking at any held-out failure: more newcomer sentences of the
# same classes. All `dev`; not trained on.
#
# First run, on the code of commit 4453410 plus the chatter fixes of its dev2 batch:
#   36/40 (0.900); "my new headphones" was first expected as "headphones", against the
#   one name policy (adjectives are part of the name): corrected to "new headphones"
phrasings:
  - {split: dev, text: "uh this one is a um grater", intent: teach, label: grater}
  - {split: dev, text: "so basically this is a stapler", intent: teach, label: stapler}
  - {split: dev, text: "i'd like to show you my new headphones", intent: teach, label: new headphones}
  - {split: dev, text: "you should remember this it's a thimble", intent: teach, label: thimble}
  - {split: dev, text: "here you have a pineapple", intent: teach, label: pineapple}
  - {split: dev, text: "this is named a dustpan", intent: teach, label: dustpan}
  - {split: dev, text: "this one name is key", intent: teach, label: key}
  - {split: dev, text: "it's a doorstop i think", intent: teach, label: doorstop}
  - {split: dev, text: "we call this thing a colander", intent: teach, label: colander}
  - {split: dev, text: "ok and this one is the nutcracker", intent: teach, label: nutcracker}
  - {split: dev, text: "and the ladle", intent: teach, label: ladle}
  - {split: dev, text: "this is my neighbour's drill", intent: teach, label: drill}
  - {split: dev, text: "these are some of my coins", intent: teach, label: coin}
  - {split: dev, text: "a tub of butter", intent: teach, label: tub of butter}
  - {split: dev, text: "this is a tin of beans", intent: teach, label: tin of beans}
  - {split: dev, text: "this is Sir Wobbles", intent: teach, label: sir wobbles}
  - {split: dev, text: "we call her Nana Bear", intent: teach, label: nana bear}
  - {split: dev, text: "it's a hat, I mean a cap", intent: teach, label: cap}
  - {split: dev, text: "this is a rake no wait a broom", intent: teach, label: broom}
  - {split: dev, text: "that's a candle, a scented one", intent: teach, label: candle}
  - {split: dev, text: "what do we call this", intent: query, label: null}
  - {split: dev, text: "so what's this one then", intent: query, label: null}
  - {split: dev, text: "do you know what i've got", intent: query, label: null}
  - {split: dev, text: "name this please", intent: query, label: null}
  - {split: dev, text: "and what about this", intent: query, label: null}
  - {split: dev, text: "is that my wallet", intent: verify, label: wallet}
  - {split: dev, text: "it's the red pen, isn't it", intent: verify, label: red pen}
  - {split: dev, text: "no that's the kettle", intent: correct, label: kettle}
  - {split: dev, text: "nope, wrong, it's a plate", intent: correct, label: plate}
  - {split: dev, text: "not the mug, the cup", intent: correct, label: cup}
  - {split: dev, text: "nah not right", intent: deny, label: null}
  - {split: dev, text: "yup", intent: confirm, label: null}
  - {split: dev, text: "that's correct well done", intent: confirm, label: null}
  - {split: dev, text: "please forget the whisk", intent: forget, label: whisk}
  - {split: dev, text: "erase the teapot", intent: forget, label: teapot}
  - {split: dev, text: "call the teddy Barnaby from now on", intent: correct, label: barnaby, kind: rename}
  - {split: dev, text: "the mug should be called cuppy", intent: correct, label: cuppy, kind: rename}
  - {split: dev, text: "undo please", intent: deny, label: null, kind: undo}
  - {split: dev, text: "what do you remember so far", intent: list, label: null}
  - {split: dev, text: "how many objects do you know", intent: list, label: null}
