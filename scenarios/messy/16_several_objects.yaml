name: a session with several objects, asked back in another order
requires: [../../../shared/data/coil100]
objects: {boat: [../../../shared/data/coil100/obj003/], pill bottle: [../../../shared/data/coil100/obj005/], floss: [../../../shared/data/coil100/obj009/], cat: [../../../shared/data/coil100/obj017/]}
turns:
  - say: "ok so this is a boat"
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png, ../../../shared/data/coil100/obj003/240.png]
    expect: {learned: [boat]}
  - say: "and here's my pill bottle"
    views: [../../../shared/data/coil100/obj005/000.png, ../../../shared/data/coil100/obj005/120.png, ../../../shared/data/coil100/obj005/240.png]
    expect: {learned: [pill bottle]}
  - say: "that one over there is the floss"
    interaction: point
    views: [../../../shared/data/coil100/obj009/000.png, ../../../shared/data/coil100/obj009/120.png, ../../../shared/data/coil100/obj009/240.png]
    expect: {learned: [floss]}
  - say: "and this little guy is a cat"
    views: [../../../shared/data/coil100/obj017/000.png, ../../../shared/data/coil100/obj017/120.png, ../../../shared/data/coil100/obj017/240.png]
    expect: {learned: [cat]}
  - say: "what is this one?"
    view: ../../../shared/data/coil100/obj009/130.png
    expect: {answer: floss}
  - say: "and this?"
    view: ../../../shared/data/coil100/obj003/250.png
    expect: {answer: boat}
  - say: "which objects do you know?"
    expect: {intent: list, reply: "4"}
