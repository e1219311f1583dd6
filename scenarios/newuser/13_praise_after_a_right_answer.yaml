name: a right answer praised; nothing new is learned from the praise
requires: [../../../shared/data/coil100]
objects: {duck: [../../../shared/data/coil100/obj003/]}
turns:
  - say: "this is a duck"
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png, ../../../shared/data/coil100/obj003/240.png]
    expect: {learned: [duck]}
  - say: "what's this one"
    view: ../../../shared/data/coil100/obj003/060.png
    expect: {answer: duck}
  - say: "yes, well done!"
    view: ../../../shared/data/coil100/obj003/060.png
    expect: {knows: [duck], not_knows: [well done, done]}
  - say: "you're a clever robot"
    view: ../../../shared/data/coil100/obj003/060.png
    expect: {learned: [], knows: [duck]}
