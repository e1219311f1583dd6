name: >-
  "call it X instead" renames
requires: [../../../shared/data/coil100]
objects: {mug: [../../../shared/data/coil100/obj045/], cup: [../../../shared/data/coil100/obj045/]}
turns:
  - say: "this is a mug"
    interaction: show
    views: [../../../shared/data/coil100/obj045/000.png, ../../../shared/data/coil100/obj045/120.png]
    expect: {learned: [mug]}
  - say: "actually, call it a cup instead"
    expect: {knows: [cup], not_knows: [mug]}
  - say: "what is this?"
    interaction: show
    view: ../../../shared/data/coil100/obj045/010.png
    expect: {answer: cup}
