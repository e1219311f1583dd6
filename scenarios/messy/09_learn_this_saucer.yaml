name: "I want you to learn this, it's a saucer"
requires: [../../../shared/data/coil100]
objects: {saucer: [../../../shared/data/coil100/obj005/]}
turns:
  - say: "I want you to learn this, it's a saucer"
    interaction: show
    views: [../../../shared/data/coil100/obj005/000.png, ../../../shared/data/coil100/obj005/120.png]
    expect: {intent: teach, label: saucer, learned: [saucer]}
