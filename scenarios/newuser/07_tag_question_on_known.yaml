name: a tag question about a known object is checked, not taught
requires: [../../../shared/data/coil100]
objects: {mug: [../../../shared/data/coil100/obj010/]}
turns:
  - say: "this is my mug"
    interaction: show
    views: [../../../shared/data/coil100/obj010/000.png, ../../../shared/data/coil100/obj010/120.png, ../../../shared/data/coil100/obj010/240.png]
    expect: {learned: [mug]}
  - say: "this is a mug, isn't it?"
    view: ../../../shared/data/coil100/obj010/060.png
    expect: {intent: verify, learned: [], knows: [mug]}
