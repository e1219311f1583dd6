name: list what it knows
turns:
  - say: "what do you know?"
    expect: {intent: list, reply: "don't know any objects yet"}
  - say: "this is an apple"
    view: views/apple_1.png
  - say: "what objects do you know"
    expect: {intent: list, reply: "one object: apple"}
  - say: "these are my plums"
    views: [views/plum_1.png, views/plum_2.png]
    expect: {label: plums, learned: [plums]}
  - say: "what have you learned so far?"
    expect: {intent: list, reply: "2.*apple and plums"}
