name: a tag question with a new name is not learned unasked
requires: [../../../shared/data/coil100]
objects: {mug: [../../../shared/data/coil100/obj010/], lamp: [../../../shared/data/coil100/obj070/]}
turns:
  - say: "this is my mug"
    interaction: show
    views: [../../../shared/data/coil100/obj010/000.png, ../../../shared/data/coil100/obj010/120.png, ../../../shared/data/coil100/obj010/240.png]
    expect: {learned: [mug]}
  - say: "that's a lamp, right?"
    view: ../../../shared/data/coil100/obj070/000.png
    expect: {intent: verify, not_knows: [lamp]}
