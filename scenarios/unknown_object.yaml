name: unknown object
description: >
  A view far from everything known is "I don't know this one"; the answer teaches it. The
  next view of it is recognised although it was seen once and the others three times: the
  answer is the nearest stored view, not a vote the better-known objects win by count.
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
    expect: {answer: box, not_knows: [pear]}
  - say: "and this one?"
    view: views/box_3.png
    expect: {answer: box}
