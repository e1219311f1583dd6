name: the robot says what it waits for
requires: [../../../shared/data/coil100]
objects: {kettle: [../../../shared/data/coil100/obj060/]}
turns:
  - say: "this is a kettle"
    expect: {state: awaiting_view, reply: "show me the kettle|kettle"}
  - wait: 6
    expect: {reply: "kettle|show|point"}
  - interaction: show
    views: [../../../shared/data/coil100/obj060/000.png, ../../../shared/data/coil100/obj060/120.png]
    expect: {learned: [kettle], state: idle}
