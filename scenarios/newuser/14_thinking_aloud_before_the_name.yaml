name: the person thinks aloud while holding the object, then names it
requires: [../../../shared/data/coil100]
objects: {stapler: [../../../shared/data/coil100/obj030/]}
turns:
  - say: "hmm let me think"
    view: ../../../shared/data/coil100/obj030/000.png
    expect: {learned: []}
  - say: "it's kind of a, um"
    view: ../../../shared/data/coil100/obj030/000.png
    expect: {learned: []}
  - say: "it's a stapler"
    view: ../../../shared/data/coil100/obj030/000.png
    expect: {knows: [stapler], not_knows: [kind of a]}
