name: a correction right after a teach relabels only that teach
requires: [../../../shared/data/coil100]
objects: {boat: [../../../shared/data/coil100/obj003/], cat: [../../../shared/data/coil100/obj017/], dog: [../../../shared/data/coil100/obj017/]}
turns:
  - say: "this is a boat"
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png]
    expect: {learned: [boat]}
  - say: "this is a cat"
    views: [../../../shared/data/coil100/obj017/000.png, ../../../shared/data/coil100/obj017/120.png]
    expect: {learned: [cat]}
  - say: "no sorry, it's a dog"
    expect: {knows: [dog, boat], not_knows: [cat]}
  - say: "what is this?"
    view: ../../../shared/data/coil100/obj017/010.png
    expect: {answer: dog}
