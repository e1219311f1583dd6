name: forget
description: Forgetting one object keeps the others; forgetting an unknown one says so.
turns:
  - say: "this is an apple"
    view: views/apple_1.png
  - say: "this is a banana"
    view: views/banana_1.png
  - say: "please forget the apple"
    expect: {intent: forget, label: apple, not_knows: [apple], knows: [banana], reply: "forgotten apple|apple is gone"}
  - say: "forget the unicorn"
    expect: {intent: forget, reply: "don't know anything called unicorn", knows: [banana]}
  - say: "what is this?"
    view: views/banana_2.png
    expect: {answer: banana}
