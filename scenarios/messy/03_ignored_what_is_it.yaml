name: the person ignores "what is it?" and teaches something else
requires: [../../../shared/data/coil100]
objects: {boat: [../../../shared/data/coil100/obj003/], cat: [../../../shared/data/coil100/obj017/], mug: [../../../shared/data/coil100/obj045/], can: [../../../shared/data/coil100/obj013/], pear: [../../../shared/data/coil100/obj025/]}
turns:
  - say: "this is my mug"
    interaction: show
    views: [../../../shared/data/coil100/obj045/000.png, ../../../shared/data/coil100/obj045/120.png, ../../../shared/data/coil100/obj045/240.png]
    expect: {learned: [mug]}
  - say: "this is a boat"
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png, ../../../shared/data/coil100/obj003/240.png]
    expect: {learned: [boat]}
  - say: "and this is a cat"
    views: [../../../shared/data/coil100/obj017/000.png, ../../../shared/data/coil100/obj017/120.png, ../../../shared/data/coil100/obj017/240.png]
    expect: {learned: [cat]}
  - say: "what's this?"
    interaction: show
    view: ../../../shared/data/coil100/obj013/000.png
    expect: {intent: query, reply: "what is it|not sure"}  # unknown, or a guess it asks about
  - say: "this is a pear"
    interaction: show
    views: [../../../shared/data/coil100/obj025/000.png, ../../../shared/data/coil100/obj025/120.png]
    expect: {learned: [pear], knows: [mug, pear]}
  - say: "what is this?"
    interaction: show
    view: ../../../shared/data/coil100/obj025/010.png
    expect: {answer: pear}
