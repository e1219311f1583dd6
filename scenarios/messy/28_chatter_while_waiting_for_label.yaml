name: chatter while the robot waits for a name is not the name
requires: [../../../shared/data/coil100, /usr/share/wordnet/index.noun]
objects: {boat: [../../../shared/data/coil100/obj003/], cat: [../../../shared/data/coil100/obj017/], mug: [../../../shared/data/coil100/obj045/], can: [../../../shared/data/coil100/obj013/]}
turns:
  - say: "this is my mug"
    views: [../../../shared/data/coil100/obj045/000.png, ../../../shared/data/coil100/obj045/120.png, ../../../shared/data/coil100/obj045/240.png]
  - say: "this is a boat"
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png, ../../../shared/data/coil100/obj003/240.png]
    expect: {learned: [boat]}
  - say: "and this is a cat"
    views: [../../../shared/data/coil100/obj017/000.png, ../../../shared/data/coil100/obj017/120.png, ../../../shared/data/coil100/obj017/240.png]
    expect: {learned: [cat]}
  - say: "what is this?"
    view: ../../../shared/data/coil100/obj013/000.png
    expect: {reply: "what is it|not sure"}  # unknown, or a guess it asks about
  - say: "it's a good question"
    expect: {learned: []}
  - say: "that's a tough one"
    expect: {learned: []}
  - say: "it's a can"
    expect: {learned: [can]}
