name: a remark about the object in the same utterance as its name
requires: [../../../shared/data/coil100]
objects: {dumbbell: [../../../shared/data/coil100/obj060/]}
turns:
  - say: "wow this is heavy, it's a dumbbell"
    view: ../../../shared/data/coil100/obj060/000.png
    expect: {knows: [dumbbell], not_knows: [heavy]}
