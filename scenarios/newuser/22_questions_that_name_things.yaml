name: questions that mention names never teach them
requires: [../../../shared/data/coil100]
objects: {cup: [../../../shared/data/coil100/obj005/]}
turns:
  - say: "do you know what a whisk is?"
    expect: {learned: []}
  - say: "is this a cup or a mug?"
    view: ../../../shared/data/coil100/obj005/000.png
    expect: {learned: [], not_knows: [cup, mug, cup or a mug]}
  - say: "this isn't a cup"
    view: ../../../shared/data/coil100/obj005/000.png
    expect: {learned: [], not_knows: [cup]}
  - say: "i don't know what this is"
    view: ../../../shared/data/coil100/obj005/000.png
    expect: {learned: []}
