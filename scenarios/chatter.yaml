name: chatter never teaches
turns:
  - say: "hello robot"
    expect: {intent: other, reply: "hello|hi"}
  - say: "the weather is nice today"
    view: views/apple_1.png
    expect: {intent: other, learned: [], not_knows: [weather]}
  - say: "this is great"
    view: views/apple_1.png
    expect: {intent: other, learned: [], not_knows: [great]}
  - say: "it's raining"
    expect: {intent: other, learned: []}
  - say: "thank you"
    expect: {intent: other, reply: "welcome|pleasure"}
  - say: "what do you know"
    expect: {reply: "don't know any objects yet"}
