name: restart in the middle
description: The memory persists when the agent stops and starts again.
turns:
  - say: "this is an apple"
    view: views/apple_1.png
  - say: "this is a banana"
    view: views/banana_1.png
  - restart: true
    expect: {knows: [apple, banana]}
  - say: "what is this?"
    view: views/apple_2.png
    expect: {answer: apple}
  - say: "no, it's a pear"
    expect: {intent: correct, learned: [pear], knows: [apple, banana, pear]}
