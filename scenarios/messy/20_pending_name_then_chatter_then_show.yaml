name: a pending name survives small talk and is learned when the object comes
requires: [../../../shared/data/coil100]
objects: {kettle: [../../../shared/data/coil100/obj060/]}
turns:
  - say: "this is a kettle"
    expect: {state: awaiting_view}
  - say: "hmm, where did I put it"
    expect: {learned: []}
  - interaction: show
    views: [../../../shared/data/coil100/obj060/000.png, ../../../shared/data/coil100/obj060/120.png]
    expect: {learned: [kettle]}
