name: ask for the object, then give up
description: With no gesture after "this is X", the robot asks once, then lets it go.
turns:
  - say: "ok so this is a box"
    expect: {state: awaiting_view, reply: "show.*box|box.*show"}
  - wait: 6
    expect: {reply: "show it to me or point", state: awaiting_view}
  - wait: 6
    expect: {reply: "never mind|leave it", state: idle, not_knows: [box]}
  - say: "what do you know?"
    expect: {intent: list, reply: "don't know any objects"}
