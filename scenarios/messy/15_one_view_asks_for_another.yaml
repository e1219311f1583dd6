name: after one view the robot asks for another side and learns it
requires: [../../../shared/data/coil100]
objects: {teddy bear: [../../../shared/data/coil100/obj052/]}
turns:
  - say: "this is a teddy bear"
    interaction: show
    view: ../../../shared/data/coil100/obj052/000.png
    expect: {learned: [teddy bear], reply: "turn|another side|other side"}
  - interaction: show
    view: ../../../shared/data/coil100/obj052/090.png
    expect: {learned: [teddy bear]}
  - interaction: show
    view: ../../../shared/data/coil100/obj052/180.png
    expect: {learned: [teddy bear]}
  - say: "what's this"
    interaction: show
    view: ../../../shared/data/coil100/obj052/170.png
    expect: {answer: teddy bear}
