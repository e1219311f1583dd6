name: wait for the gesture
description: "\"This is a mug\" before the mug is shown: the robot asks for it, then learns the view."
turns:
  - say: "this is my mug"
    expect: {intent: teach, label: mug, mode: clarify, state: awaiting_view, reply: "show.*mug|mug.*show", not_knows: [mug]}
  - interaction: show
    view: views/mug_1.png
    expect: {learned: [mug], knows: [mug], state: idle, reply: "mug"}
  - say: "what is this?"
    interaction: point
    view: views/mug_2.png
    expect: {answer: mug}
