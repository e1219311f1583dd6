name: correct a wrong answer
description: The robot names the wrong object; the correction teaches the view under the right name.
turns:
  - say: "this is an apple"
    view: views/apple_1.png
  - say: "this is a ball"
    view: views/ball_1.png
  - say: "what is this?"
    view: views/plum_1.png
    expect: {intent: query}
  - say: "no, that's a plum"
    expect: {intent: correct, label: plum, learned: [plum], knows: [apple, ball, plum]}
  - say: "what is this?"
    view: views/plum_2.png
    expect: {answer: plum}
