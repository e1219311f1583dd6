name: the person repairs the name mid-sentence
requires: [../../../shared/data/coil100]
objects: {mug: [../../../shared/data/coil100/obj010/]}
turns:
  - say: "this is a cup, no wait, a mug"
    interaction: show
    views: [../../../shared/data/coil100/obj010/000.png, ../../../shared/data/coil100/obj010/090.png]
    expect: {learned: [mug], not_knows: [cup, cup no wait a mug]}
  - say: "what is this?"
    view: ../../../shared/data/coil100/obj010/180.png
    expect: {intent: query, answer: mug}
