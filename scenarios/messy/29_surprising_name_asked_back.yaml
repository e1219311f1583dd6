name: a surprising name is asked back, and learned when confirmed
requires: [../../../shared/data/coil100, /usr/share/wordnet/index.noun]
objects: {gift: [../../../shared/data/coil100/obj052/]}
turns:
  - say: "this is my gift"
    views: [../../../shared/data/coil100/obj052/000.png, ../../../shared/data/coil100/obj052/120.png]
    expect: {learned: [], reply: "gift"}
  - say: "yes"
    expect: {learned: [gift]}
