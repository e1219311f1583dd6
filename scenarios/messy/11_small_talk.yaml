name: small talk gets natural replies
turns:
  - say: "hi there"
    expect: {intent: other, reply: "hello|hi"}
  - say: "how are you?"
    expect: {intent: other, learned: [], reply: "fine|good|well|ready"}
  - say: "great job"
    expect: {learned: [], reply: "thank"}
  - say: "thanks, that's all for today"
    expect: {learned: [], reply: "bye|see you|welcome"}
