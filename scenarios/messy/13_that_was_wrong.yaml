name: >-
  "that was wrong" asks again and learns the answer
requires: [../../../shared/data/coil100]
objects: {shampoo: [../../../shared/data/coil100/obj013/], lotion: [../../../shared/data/coil100/obj013/]}
turns:
  - say: "this is a shampoo"
    interaction: show
    views: [../../../shared/data/coil100/obj013/000.png, ../../../shared/data/coil100/obj013/120.png]
    expect: {learned: [shampoo]}
  - say: "oops, that was wrong"
    expect: {state: awaiting_label, not_knows: [shampoo]}
  - say: "it's called lotion"
    expect: {learned: [lotion], knows: [lotion], not_knows: [shampoo]}
