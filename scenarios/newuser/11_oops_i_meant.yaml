name: a teach fixed at once with "oops, I meant"
requires: [../../../shared/data/coil100]
objects: {cup: [../../../shared/data/coil100/obj005/], mug: [../../../shared/data/coil100/obj005/]}
turns:
  - say: "this is a cup"
    interaction: show
    views: [../../../shared/data/coil100/obj005/000.png, ../../../shared/data/coil100/obj005/090.png, ../../../shared/data/coil100/obj005/180.png]
    expect: {learned: [cup]}
  - say: "oops, I meant mug"
    view: ../../../shared/data/coil100/obj005/000.png
    expect: {knows: [mug], not_knows: [cup]}
