name: a trailing please does not break queries
requires: [../../../shared/data/coil100]
objects: {boat: [../../../shared/data/coil100/obj003/]}
turns:
  - say: "this is a boat please"
    interaction: show
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png, ../../../shared/data/coil100/obj003/240.png]
    expect: {intent: teach, label: boat, learned: [boat]}
  - say: "what is this please?"
    interaction: show
    view: ../../../shared/data/coil100/obj003/010.png
    expect: {intent: query, answer: boat}
  - say: "what do you know, please"
    expect: {intent: list, reply: "boat"}
  - say: "forget the boat please"
    expect: {intent: forget, not_knows: [boat]}
