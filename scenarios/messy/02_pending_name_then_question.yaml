name: a pending name does not swallow a question
requires: [../../../shared/data/coil100]
objects: {mug: [../../../shared/data/coil100/obj045/], kettle: [], stapler: [../../../shared/data/coil100/obj060/]}
turns:
  - say: "this is my mug"
    interaction: show
    views: [../../../shared/data/coil100/obj045/000.png, ../../../shared/data/coil100/obj045/120.png, ../../../shared/data/coil100/obj045/240.png]
    expect: {learned: [mug]}
  - say: "it's a kettle"
    expect: {state: awaiting_view, not_knows: [kettle]}
  - say: "what is this?"
    interaction: show
    view: ../../../shared/data/coil100/obj060/000.png
    expect: {intent: query, learned: [], not_knows: [kettle]}
