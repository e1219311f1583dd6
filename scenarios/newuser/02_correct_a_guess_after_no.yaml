name: no no no, that's a saucepan, after a wrong answer
requires: [../../../shared/data/coil100]
objects: {duck: [../../../shared/data/coil100/obj003/], saucepan: [../../../shared/data/coil100/obj020/]}
turns:
  - say: "this is a duck"
    interaction: show
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png, ../../../shared/data/coil100/obj003/240.png]
    expect: {learned: [duck]}
  - say: "what's this?"
    view: ../../../shared/data/coil100/obj020/000.png
    expect: {intent: query, learned: []}
  - say: "no no no, that is a saucepan"
    view: ../../../shared/data/coil100/obj020/000.png
    expect: {knows: [duck, saucepan]}
  - say: "and this one?"
    view: ../../../shared/data/coil100/obj003/060.png
    expect: {answer: duck}
