name: a surprising name asked back and denied teaches nothing
requires: [../../../shared/data/coil100, /usr/share/wordnet/index.noun]
objects: {}
turns:
  - say: "this is my life"
    views: [../../../shared/data/coil100/obj052/000.png]
    expect: {learned: []}
  - say: "no"
    expect: {learned: [], not_knows: [life]}
  - say: "what do you know"
    expect: {reply: "don't know any"}
