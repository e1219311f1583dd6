name: an afterthought after the name is not part of it
requires: [../../../shared/data/coil100]
objects: {apple: [../../../shared/data/coil100/obj060/]}
turns:
  - say: "this is an apple, a red one"
    interaction: show
    views: [../../../shared/data/coil100/obj060/000.png, ../../../shared/data/coil100/obj060/120.png]
    expect: {learned: [apple], not_knows: [red one, apple a red one]}
