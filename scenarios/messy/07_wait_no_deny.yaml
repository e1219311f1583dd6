name: >-
  "wait, no" is a denial too
requires: [../../../shared/data/coil100]
objects: {tin: [../../../shared/data/coil100/obj009/], box: [../../../shared/data/coil100/obj009/]}
turns:
  - say: "this is a tin"
    interaction: show
    views: [../../../shared/data/coil100/obj009/000.png, ../../../shared/data/coil100/obj009/120.png]
    expect: {learned: [tin]}
  - say: "wait, no"
    expect: {intent: deny, not_knows: [tin]}
  - say: "a box"
    expect: {learned: [box], not_knows: [tin]}
