name: chatter said while holding something up teaches nothing
requires: [../../../shared/data/coil100]
objects: {}
turns:
  - say: "this is the best day ever"
    interaction: show
    view: ../../../shared/data/coil100/obj050/000.png
    expect: {learned: []}
  - say: "that's a lot of stuff"
    interaction: show
    view: ../../../shared/data/coil100/obj050/000.png
    expect: {learned: []}
  - say: "hmm, let me think"
    interaction: show
    view: ../../../shared/data/coil100/obj050/000.png
    expect: {learned: []}
  - say: "what do you know?"
    expect: {intent: list, learned: []}
