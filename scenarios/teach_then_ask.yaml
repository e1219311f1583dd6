name: teach then ask
description: The basic loop - show an object, name it, later ask what it is.
turns:
  - say: "this is an apple"
    interaction: show
    view: views/apple_1.png
    expect: {intent: teach, label: apple, mode: teach, learned: [apple], knows: [apple], reply: "apple"}
  - say: "and this is a banana"
    view: views/banana_1.png
    expect: {intent: teach, label: banana, knows: [apple, banana]}
  - say: "what is this?"
    interaction: show
    view: views/apple_2.png
    expect: {intent: query, mode: query, answer: apple, reply: "apple", state: idle}
  - say: "and what's this?"
    view: views/banana_3.png
    expect: {intent: query, answer: banana}
