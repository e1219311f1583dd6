name: >-
  "no wait" takes back the teach just made
requires: [../../../shared/data/coil100]
objects: {cup: [../../../shared/data/coil100/obj031/], bowl: [../../../shared/data/coil100/obj031/]}
turns:
  - say: "this is a cup"
    interaction: show
    views: [../../../shared/data/coil100/obj031/000.png, ../../../shared/data/coil100/obj031/120.png]
    expect: {learned: [cup]}
  - say: "no wait"
    expect: {intent: deny, state: awaiting_label, not_knows: [cup]}
  - say: "it's a bowl"
    expect: {learned: [bowl], knows: [bowl], not_knows: [cup]}
