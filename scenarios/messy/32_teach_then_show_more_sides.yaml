name: several extra sides shown without words after a one-view teach
requires: [../../../shared/data/icub]
objects: {yellow cup: [../../../shared/data/icub/ycup/]}
turns:
  - say: "this is a yellow cup"
    view: ../../../shared/data/icub/ycup/hook-draw-after-00.jpg
    expect: {learned: [yellow cup]}
  # the next robot-camera frame lies between 1 and 1.5x the open-set threshold of the one
  # view taught: asked about, not taken silently (docs/dialogue.md, other sides)
  - interaction: show
    view: ../../../shared/data/icub/ycup/hook-draw-after-01.jpg
    expect: {reply: "from another side|still the yellow cup", state: awaiting_confirmation}
  - say: "yes"
    expect: {learned: [yellow cup]}
  - say: "thanks"
    expect: {reply: "welcome|pleasure"}
