name: a question with a guess in it never teaches
requires: [../../../shared/data/coil100]
objects: {bottle: [../../../shared/data/coil100/obj030/]}
turns:
  - say: "what is this, a pear?"
    interaction: show
    view: ../../../shared/data/coil100/obj030/000.png
    expect: {learned: [], not_knows: [pear]}
  - say: "it's a bottle"
    view: ../../../shared/data/coil100/obj030/000.png
    expect: {knows: [bottle], not_knows: [pear]}
