name: the person moves on to forgetting; the pending name is dropped
requires: [../../../shared/data/coil100]
objects: {mug: [../../../shared/data/coil100/obj045/], kettle: []}
turns:
  - say: "this is my mug"
    views: [../../../shared/data/coil100/obj045/000.png, ../../../shared/data/coil100/obj045/120.png]
    expect: {learned: [mug]}
  - say: "this is a kettle"
    expect: {state: awaiting_view}
  - say: "forget the mug"
    expect: {intent: forget, not_knows: [mug], state: idle}
  - interaction: show
    views: [../../../shared/data/coil100/obj060/000.png]
    expect: {learned: [], not_knows: [kettle]}
