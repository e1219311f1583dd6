name: unknown object
description: >
  A view far from everything known is "I don't know this one"; the answer teaches it. With the
  paper's 3-NN majority a once-seen object is outvoted by objects seen three times, so the next
  view of it is only a guess: the robot asks, is corrected, and then knows it.
turns:
  - say: "this is an apple"
    views: [views/apple_1.png, views/apple_2.png, views/apple_3.png]
  - say: "this is a banana"
    views: [views/banana_1.png, views/banana_2.png, views/banana_3.png]
  - say: "this is a mug"
    views: [views/mug_1.png, views/mug_2.png, views/mug_3.png]
  - say: "what is this?"
    view: views/box_1.png
    expect: {answer: null, state: awaiting_label, reply: "don't know this one|haven't seen this"}
  - say: "it's a box"
    expect: {learned: [box], state: idle}
  - say: "what is this?"
    view: views/box_2.png
    expect: {state: awaiting_confirmation, reply: "am I right|not sure"}
  - say: "no, it's a box"
    expect: {intent: correct, learned: [box], state: idle}
  - say: "and this one?"
    view: views/box_3.png
    expect: {answer: box}
