name: a question while the robot waits for yes/no is answered, not taken as a name
requires: [../../../shared/data/coil100, /usr/share/wordnet/index.noun]
objects: {gift: [../../../shared/data/coil100/obj052/], boat: [../../../shared/data/coil100/obj003/]}
turns:
  - say: "this is a boat"
    views: [../../../shared/data/coil100/obj003/000.png, ../../../shared/data/coil100/obj003/120.png, ../../../shared/data/coil100/obj003/240.png]
    expect: {learned: [boat]}
  - say: "this is my gift"
    views: [../../../shared/data/coil100/obj052/000.png]
    expect: {learned: []}
  - say: "what is this?"
    view: ../../../shared/data/coil100/obj003/010.png
    expect: {intent: query, answer: boat, learned: []}
