name: this is not a cup teaches nothing, then the name follows
requires: [../../../shared/data/coil100]
objects: {bowl: [../../../shared/data/coil100/obj041/]}
turns:
  - say: "this is not a cup"
    view: ../../../shared/data/coil100/obj041/000.png
    expect: {learned: [], not_knows: [cup]}
  - say: "it's a bowl"
    view: ../../../shared/data/coil100/obj041/000.png
    expect: {knows: [bowl], not_knows: [cup]}
