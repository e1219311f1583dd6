name: pointing at blocks (NICO robot camera)
description: >
  Real robot-camera frames of a person pointing at one of three blocks: perception finds the
  point and the block the finger reaches, the dialogue teaches it; later frames are asked about.
  Frames 15-16 have no pointing: with three blocks in view, a speak-only teach is ambiguous.
requires: [../../shared/data/pointing_nico/frames]
turns:
  - say: "this is the red block"
    frame: ../../shared/data/pointing_nico/frames/frame0.jpg
    expect: {interaction: point, intent: teach, learned: [red block]}
  - say: "and this one is the yellow block"
    frame: ../../shared/data/pointing_nico/frames/frame4.jpg
    expect: {interaction: point, learned: [yellow block]}
  - say: "that's a green block"
    frame: ../../shared/data/pointing_nico/frames/frame7.jpg
    expect: {interaction: point, learned: [green block]}
  - say: "what is this?"
    frame: ../../shared/data/pointing_nico/frames/frame13.jpg
    expect: {interaction: point, answer: red block}
  - say: "and this?"
    frame: ../../shared/data/pointing_nico/frames/frame11.jpg
    expect: {interaction: point, answer: yellow block}
  - say: "what am I pointing at?"
    frame: ../../shared/data/pointing_nico/frames/frame9.jpg
    expect: {interaction: point, answer: green block}
  - say: "this is a blue block"
    frame: ../../shared/data/pointing_nico/frames/frame16.jpg
    expect: {interaction: speak, mode: clarify, state: awaiting_view, reply: "which|point at", not_knows: [blue block]}
