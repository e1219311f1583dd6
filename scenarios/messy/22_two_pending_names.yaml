name: two names in a row before any object; the second object brings its own name
requires: [../../../shared/data/coil100, ../../../shared/data/icub]
objects: {lemon: [../../../shared/data/icub/lemon/], strawberry: []}
turns:
  - say: "this is a strawberry"
    expect: {state: awaiting_view}
  - say: "and this is a lemon"
    interaction: show
    views: [../../../shared/data/icub/lemon/hook-draw-after-00.jpg, ../../../shared/data/icub/lemon/hook-draw-after-01.jpg]
    expect: {learned: [lemon], not_knows: [strawberry]}
  - interaction: show
    view: ../../../shared/data/icub/lemon/hook-draw-after-02.jpg
    expect: {not_knows: [strawberry]}
