name: speak-only teaching
description: No gesture - one object in view is taken; two in view make the robot ask.
turns:
  - say: "this is a ball"
    interaction: speak
    candidates: [views/ball_1.png]
    expect: {mode: teach, learned: [ball]}
  - say: "this is a cup"
    candidates: [views/cup_1.png, views/mug_1.png]
    expect: {mode: clarify, state: awaiting_view, reply: "which one|point at", not_knows: [cup]}
  - interaction: point
    view: views/cup_1.png
    expect: {learned: [cup], state: idle}
  - say: "what is this?"
    view: views/cup_2.png
    expect: {answer: cup}
