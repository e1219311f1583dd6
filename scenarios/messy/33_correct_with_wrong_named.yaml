name: >-
  "it's not a cup, it's a glass" after a teach
requires: [../../../shared/data/coil100]
objects: {cup: [../../../shared/data/coil100/obj031/], glass: [../../../shared/data/coil100/obj031/]}
turns:
  - say: "this is a cup"
    views: [../../../shared/data/coil100/obj031/000.png, ../../../shared/data/coil100/obj031/120.png]
    expect: {learned: [cup]}
  - say: "it's not a cup, it's a glass"
    expect: {knows: [glass], not_knows: [cup]}
