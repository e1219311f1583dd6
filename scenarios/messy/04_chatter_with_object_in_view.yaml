name: chatter shaped like teaching, with an object in view
requires: [../../../shared/data/coil100, /usr/share/wordnet/index.noun]
objects: {}
turns:
  - say: "it's a beautiful day"
    interaction: show
    view: ../../../shared/data/coil100/obj045/000.png
    expect: {learned: [], not_knows: [beautiful day]}
  - say: "that's a good question"
    interaction: show
    view: ../../../shared/data/coil100/obj045/000.png
    expect: {learned: [], not_knows: [good question]}
  - say: "this is my favourite"
    interaction: show
    view: ../../../shared/data/coil100/obj045/000.png
    expect: {learned: [], not_knows: [favourite]}
  - say: "this is my first time"
    interaction: show
    view: ../../../shared/data/coil100/obj045/000.png
    expect: {learned: [], not_knows: [first time]}
  - say: "this is the end"
    interaction: show
    view: ../../../shared/data/coil100/obj045/000.png
    expect: {learned: []}
  - say: "I want to show you some things"
    interaction: show
    view: ../../../shared/data/coil100/obj045/000.png
    expect: {learned: []}
  - say: "what do you know?"
    expect: {intent: list, reply: "don't know any"}
