name: two objects taught, then what the robot knows
requires: [../../../shared/data/coil100]
objects: {duck: [../../../shared/data/coil100/obj003/], teapot: [../../../shared/data/coil100/obj012/]}
turns:
  - say: "this is a duck"
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png]
    expect: {learned: [duck]}
  - say: "here we have a teapot"
    views: [../../../shared/data/coil100/obj012/000.png, ../../../shared/data/coil100/obj012/120.png]
    expect: {learned: [teapot]}
  - say: "so what do you know now?"
    expect: {intent: list, reply: "duck.*teapot|teapot.*duck"}
