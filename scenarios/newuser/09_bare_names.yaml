name: names said alone while showing, and as an answer
requires: [../../../shared/data/coil100]
objects: {orange: [../../../shared/data/coil100/obj080/], plum: [../../../shared/data/coil100/obj081/]}
turns:
  - say: "an orange"
    interaction: show
    views: [../../../shared/data/coil100/obj080/000.png, ../../../shared/data/coil100/obj080/120.png]
    expect: {learned: [orange]}
  - say: "what is this?"
    view: ../../../shared/data/coil100/obj081/000.png
    expect: {intent: query}
  - say: "a plum"
    view: ../../../shared/data/coil100/obj081/000.png
    expect: {knows: [orange, plum]}
