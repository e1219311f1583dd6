name: several extra sides shown without words after a one-view teach
requires: [../../../shared/data/icub]
objects: {yellow cup: [../../../shared/data/icub/ycup/]}
turns:
  - say: "this is a yellow cup"
    view: ../../../shared/data/icub/ycup/hook-draw-after-00.jpg
    expect: {learned: [yellow cup]}
  - interaction: show
    view: ../../../shared/data/icub/ycup/hook-draw-after-01.jpg
    expect: {learned: [yellow cup]}
  - say: "thanks"
    expect: {reply: "welcome|pleasure"}
