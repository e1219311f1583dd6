name: speak-only teaching with one toy on the iCub table
requires: [../../../shared/data/icub]
objects: {orange: [../../../shared/data/icub/orange/]}
turns:
  - say: "this is an orange"
    frame: ../../../shared/data/icub/orange/hook-draw-after-00.jpg
    expect: {interaction: speak, learned: [orange]}
