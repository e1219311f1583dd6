name: pointing frames with chatter in between
requires: [../../../shared/data/pointing_nico/frames]
objects: {red block: [../../../shared/data/pointing_nico/frames/frame0.jpg, ../../../shared/data/pointing_nico/frames/frame1.jpg, ../../../shared/data/pointing_nico/frames/frame13.jpg], yellow block: [../../../shared/data/pointing_nico/frames/frame4.jpg, ../../../shared/data/pointing_nico/frames/frame11.jpg]}
turns:
  - say: "look at this"
    frame: ../../../shared/data/pointing_nico/frames/frame0.jpg
    expect: {learned: []}
  - say: "this is the red block"
    frame: ../../../shared/data/pointing_nico/frames/frame1.jpg
    expect: {interaction: point, learned: [red block]}
  - say: "that's a nice one isn't it"
    frame: ../../../shared/data/pointing_nico/frames/frame4.jpg
    expect: {learned: []}
  - say: "this is the yellow block"
    frame: ../../../shared/data/pointing_nico/frames/frame4.jpg
    expect: {learned: [yellow block]}
  - say: "what is this?"
    frame: ../../../shared/data/pointing_nico/frames/frame13.jpg
    expect: {answer: red block}
