name: deny then name it
description: No to a guess makes the robot ask; the bare answer teaches the view.
turns:
  - say: "this is an apple"
    view: views/apple_1.png
  - say: "this is a pear"
    view: views/pear_1.png
  - say: "what is this?"
    view: views/pear_3.png
    expect: {state: awaiting_confirmation}
  - say: "no"
    expect: {intent: deny, state: awaiting_label, reply: "what is it"}
  - say: "a lemon"
    expect: {learned: [lemon], knows: [lemon], state: idle}
  - say: "what is it?"
    view: views/pear_3.png
    expect: {answer: lemon}
