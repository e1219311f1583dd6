name: verify
description: 'Asked "is this an X?", the robot says yes, or what it thinks it is.'
turns:
  - say: "this is an apple"
    view: views/apple_1.png
    expect: {learned: [apple]}
  - say: "this is a banana"
    view: views/banana_1.png
    expect: {learned: [banana]}
  - say: "is this an apple?"
    view: views/apple_2.png
    expect: {intent: verify, label: apple, mode: verify, answer: apple, reply: "^yes"}
  - say: "Is this an apple?"
    view: views/banana_1.png
    expect: {intent: verify, answer: banana, reply: "banana", state: idle}
