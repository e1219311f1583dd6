name: a surprising name is asked back, and learned when confirmed
requires: [../../../shared/data/coil100, /usr/share/wordnet/index.noun]
objects: {favourite: [../../../shared/data/coil100/obj052/]}
turns:
  - say: "this is my favourite"
    views: [../../../shared/data/coil100/obj052/000.png, ../../../shared/data/coil100/obj052/120.png]
    expect: {learned: [], reply: "favourite"}
  - say: "yes"
    expect: {learned: [favourite]}
