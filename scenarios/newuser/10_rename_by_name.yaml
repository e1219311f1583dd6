name: a known object renamed by its name, with nothing in view
requires: [../../../shared/data/coil100]
objects: {jar: [../../../shared/data/coil100/obj032/], vase: [../../../shared/data/coil100/obj032/], bottle: [../../../shared/data/coil100/obj030/]}
turns:
  - say: "this is a jar"
    interaction: show
    views: [../../../shared/data/coil100/obj032/000.png, ../../../shared/data/coil100/obj032/120.png]
    expect: {learned: [jar]}
  - say: "and this is a bottle"
    interaction: show
    views: [../../../shared/data/coil100/obj030/000.png, ../../../shared/data/coil100/obj030/120.png]
    expect: {learned: [bottle]}
  - say: "the jar is actually a vase"
    expect: {intent: correct, label: vase, knows: [vase, bottle], not_knows: [jar], reply: vase}
  - say: "rename the teapot to kettle"
    expect: {knows: [vase, bottle], not_knows: [kettle, teapot], reply: teapot}
  - say: "what is this?"
    view: ../../../shared/data/coil100/obj032/240.png
    expect: {answer: vase}
