name: a wrong answer is denied and the right name is learned for that view only
requires: [../../../shared/data/coil100]
objects: {boat: [../../../shared/data/coil100/obj003/], cat: [../../../shared/data/coil100/obj017/], "toy car": [../../../shared/data/coil100/obj020/]}
turns:
  - say: "this is a boat"
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png, ../../../shared/data/coil100/obj003/240.png]
  - say: "this is a cat"
    views: [../../../shared/data/coil100/obj017/000.png, ../../../shared/data/coil100/obj017/120.png, ../../../shared/data/coil100/obj017/240.png]
  - say: "what is this?"
    view: ../../../shared/data/coil100/obj020/000.png
  - say: "no, that's a toy car"
    expect: {learned: [toy car]}
  - say: "what is this?"
    view: ../../../shared/data/coil100/obj003/010.png
    expect: {answer: boat}
