name: the robot guesses wrong, the person says no and names it in a sentence with the wrong name
requires: [../../../shared/data/coil100]
objects: {cup: [../../../shared/data/coil100/obj005/], pot: [../../../shared/data/coil100/obj012/]}
turns:
  - say: "this is a cup"
    interaction: show
    views: [../../../shared/data/coil100/obj005/000.png, ../../../shared/data/coil100/obj005/090.png, ../../../shared/data/coil100/obj005/180.png]
    expect: {learned: [cup]}
  - say: "what is this?"
    view: ../../../shared/data/coil100/obj012/000.png
  - say: "no, it's not a cup, it's a pot"
    view: ../../../shared/data/coil100/obj012/000.png
    expect: {knows: [cup, pot]}
  - say: "and what's this one?"
    view: ../../../shared/data/coil100/obj005/090.png
    expect: {answer: cup}
