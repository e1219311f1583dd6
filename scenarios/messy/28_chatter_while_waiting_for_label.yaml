name: chatter while the robot waits for a name is not the name
requires: [../../../shared/data/coil100]
objects: {mug: [../../../shared/data/coil100/obj045/], can: [../../../shared/data/coil100/obj013/]}
turns:
  - say: "this is my mug"
    views: [../../../shared/data/coil100/obj045/000.png, ../../../shared/data/coil100/obj045/120.png, ../../../shared/data/coil100/obj045/240.png]
  - say: "what is this?"
    view: ../../../shared/data/coil100/obj013/000.png
    expect: {state: awaiting_label}
  - say: "it's a good question"
    expect: {learned: []}
  - say: "that's a tough one"
    expect: {learned: []}
  - say: "it's a can"
    expect: {learned: [can]}
