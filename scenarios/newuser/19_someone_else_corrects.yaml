name: one person names the object, another corrects at once with "no wait"
requires: [../../../shared/data/coil100]
objects: {lemon: [../../../shared/data/coil100/obj047/], orange: [../../../shared/data/coil100/obj047/]}
turns:
  - say: "this is a lemon"
    interaction: show
    views: [../../../shared/data/coil100/obj047/000.png, ../../../shared/data/coil100/obj047/090.png]
    expect: {learned: [lemon]}
  - say: "no wait, that's an orange"
    view: ../../../shared/data/coil100/obj047/000.png
    expect: {knows: [orange], not_knows: [lemon]}
