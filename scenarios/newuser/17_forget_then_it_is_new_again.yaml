name: forgotten, then shown again and taught again under another name
requires: [../../../shared/data/coil100]
objects: {duck: [../../../shared/data/coil100/obj003/], rubber duck: [../../../shared/data/coil100/obj003/]}
turns:
  - say: "this is a duck"
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png]
    expect: {learned: [duck]}
  - say: "please forget the duck"
    expect: {not_knows: [duck]}
  - say: "this is a rubber duck"
    view: ../../../shared/data/coil100/obj003/060.png
    expect: {knows: [rubber duck], not_knows: [duck]}
