name: the robot asks what it is; the answer comes as a whole sentence
requires: [../../../shared/data/coil100]
objects: {teapot: [../../../shared/data/coil100/obj012/]}
turns:
  - say: "what is this?"
    view: ../../../shared/data/coil100/obj012/000.png
    expect: {intent: query, learned: []}
  - say: "that would be a teapot"
    view: ../../../shared/data/coil100/obj012/000.png
    expect: {knows: [teapot]}
  - say: "and what's this one?"
    view: ../../../shared/data/coil100/obj012/040.png
    expect: {answer: teapot}
