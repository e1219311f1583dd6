name: a name said before its object, then a new object with its own name
description: The pending "strawberry" must not grab the pepper; the pepper is learned as itself.
requires: [../../../shared/data/coil100]
objects: {green pepper: [../../../shared/data/coil100/obj045/], strawberry: [../../../shared/data/coil100/obj017/]}
turns:
  - say: "this is a strawberry"
    expect: {intent: teach, state: awaiting_view, not_knows: [strawberry]}
  - say: "this is a green pepper"
    interaction: show
    views: [../../../shared/data/coil100/obj045/000.png, ../../../shared/data/coil100/obj045/120.png]
    expect: {learned: [green pepper], not_knows: [strawberry]}
  - say: "what is this?"
    interaction: show
    view: ../../../shared/data/coil100/obj045/010.png
    expect: {intent: query, answer: green pepper}
  - say: "this is a strawberry"
    interaction: show
    views: [../../../shared/data/coil100/obj017/000.png, ../../../shared/data/coil100/obj017/120.png]
    expect: {learned: [strawberry], knows: [green pepper, strawberry]}
