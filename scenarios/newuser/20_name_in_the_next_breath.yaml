name: the sentence breaks off before the name, which comes in the next utterance
requires: [../../../shared/data/coil100]
objects: {banana: [../../../shared/data/coil100/obj011/]}
turns:
  - say: "this is a"
    view: ../../../shared/data/coil100/obj011/000.png
    expect: {learned: []}
  - say: "banana"
    view: ../../../shared/data/coil100/obj011/000.png
    expect: {knows: [banana], not_knows: [a]}
