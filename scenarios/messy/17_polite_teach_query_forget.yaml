name: polite phrasings
requires: [../../../shared/data/coil100]
objects: {lotion bottle: [../../../shared/data/coil100/obj013/]}
turns:
  - say: "could you please remember that this is a lotion bottle"
    views: [../../../shared/data/coil100/obj013/000.png, ../../../shared/data/coil100/obj013/120.png, ../../../shared/data/coil100/obj013/240.png]
    expect: {intent: teach, label: lotion bottle, learned: [lotion bottle]}
  - say: "would you mind telling me what this is?"
    view: ../../../shared/data/coil100/obj013/010.png
    expect: {intent: query, answer: lotion bottle}
  - say: "thank you so much"
    expect: {reply: "welcome|pleasure"}
  - say: "please forget the lotion bottle"
    expect: {intent: forget, not_knows: [lotion bottle]}
