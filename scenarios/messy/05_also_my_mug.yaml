name: also is not part of the name
requires: [../../../shared/data/coil100]
objects: {mug: [../../../shared/data/coil100/obj045/]}
turns:
  - say: "this is my mug"
    interaction: show
    views: [../../../shared/data/coil100/obj045/000.png, ../../../shared/data/coil100/obj045/120.png]
    expect: {learned: [mug]}
  - say: "this is also my mug"
    interaction: show
    view: ../../../shared/data/coil100/obj045/240.png
    expect: {intent: teach, label: mug, learned: [mug], not_knows: [also my mug]}
