name: a question naming a duck about an unknown object never teaches duck
requires: [../../../shared/data/coil100]
objects: {teapot: [../../../shared/data/coil100/obj012/]}
turns:
  - say: "is this a duck?"
    view: ../../../shared/data/coil100/obj012/000.png
    expect: {learned: [], not_knows: [duck]}
  - say: "no, silly, it's a teapot"
    view: ../../../shared/data/coil100/obj012/000.png
    expect: {knows: [teapot], not_knows: [duck]}
