name: correct right after teaching
description: A slip of the tongue is fixed at once - the wrong new label is taken back.
turns:
  - say: "this is an apple"
    view: views/pear_1.png
    expect: {intent: teach, learned: [apple], knows: [apple]}
  - say: "no, it's a pear"
    expect: {intent: correct, label: pear, learned: [pear], knows: [pear], not_knows: [apple], reply: "pear"}
  - say: "this is an apple"
    view: views/apple_1.png
    expect: {learned: [apple], knows: [apple, pear]}
  - say: "what is this?"
    view: views/pear_2.png
    expect: {answer: pear}
  - say: "and this?"
    view: views/apple_2.png
    expect: {intent: query, answer: apple}
