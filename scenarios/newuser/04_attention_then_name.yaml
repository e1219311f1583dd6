name: an attention-getter, then the name
requires: [../../../shared/data/coil100]
objects: {pencil sharpener: [../../../shared/data/coil100/obj040/], cheese grater: [../../../shared/data/coil100/obj041/]}
turns:
  - say: "look at this, a pencil sharpener"
    interaction: show
    views: [../../../shared/data/coil100/obj040/000.png, ../../../shared/data/coil100/obj040/180.png]
    expect: {learned: [pencil sharpener]}
  - say: "see this? it's a cheese grater"
    interaction: show
    views: [../../../shared/data/coil100/obj041/000.png, ../../../shared/data/coil100/obj041/180.png]
    expect: {learned: [cheese grater]}
  - say: "what am I holding?"
    view: ../../../shared/data/coil100/obj040/090.png
    expect: {answer: pencil sharpener}
