name: a tag question about a known object
requires:
- ../../../../../shared/data/coil100
objects:
  lemon:
  - ../../../../../shared/data/coil100/obj047/
turns:
- say: this is a lemon
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj047/000.png
  - ../../../../../shared/data/coil100/obj047/120.png
  expect:
    learned:
    - lemon
- say: a lemon, right?
  view: ../../../../../shared/data/coil100/obj047/240.png
  expect:
    intent: verify
    label: lemon
    answer: lemon
