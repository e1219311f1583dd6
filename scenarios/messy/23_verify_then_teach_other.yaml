name: a verify question is answered, then a new teach is its own
requires: [../../../shared/data/coil100]
objects: {mug: [../../../shared/data/coil100/obj045/], boat: [../../../shared/data/coil100/obj003/]}
turns:
  - say: "this is my mug"
    views: [../../../shared/data/coil100/obj045/000.png, ../../../shared/data/coil100/obj045/120.png, ../../../shared/data/coil100/obj045/240.png]
    expect: {learned: [mug]}
  - say: "is this a mug?"
    view: ../../../shared/data/coil100/obj045/010.png
    expect: {intent: verify, answer: mug, reply: "yes"}
  - say: "and this is a boat"
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png]
    expect: {learned: [boat]}
