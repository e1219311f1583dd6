name: '"X, I mean Y": the repaired name wins'
requires:
- ../../../../../shared/data/coil100
objects:
  glass:
  - ../../../../../shared/data/coil100/obj031/
  cup: []
turns:
- say: this is a cup, I mean a glass
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj031/000.png
  - ../../../../../shared/data/coil100/obj031/120.png
  expect:
    learned:
    - glass
    not_knows:
    - cup
- say: and what's this?
  view: ../../../../../shared/data/coil100/obj031/240.png
  expect:
    intent: query
    answer: glass
