name: bad input keeps the agent running
turns:
  - say: ""
    expect: {intent: other, error: "empty utterance"}
  - say: "   "
    expect: {intent: other, error: "empty utterance"}
  - say: "this is an apple"
    view: views/no_such_view.png
    expect: {error: "no_such_view.png", learned: [], state: awaiting_view}
  - interaction: show
    view: views/apple_1.png
    expect: {learned: [apple]}
  - say: "ℌ𝔢𝔩𝔩𝔬 ☃ 你好 🙂 \u202e"
    expect: {intent: other, learned: []}
  - say: "what is this?"
    view: views/apple_2.png
    expect: {answer: apple}
