name: confirm loop
description: An unsure answer asks "am I right?"; yes teaches the view under the guess.
turns:
  - say: "this is an apple"
    view: views/apple_1.png
  - say: "this is a pear"
    view: views/pear_1.png
  - say: "what is this?"
    view: views/pear_3.png
    expect: {answer: pear, reply: "pear.*(right|sure)", state: awaiting_confirmation}
  - say: "yes"
    expect: {intent: confirm, learned: [pear], state: idle}
  - say: "what's this?"
    view: views/pear_3.png
    expect: {answer: pear, state: idle, reply: "pear"}
