name: non-native English to teach and to ask
requires:
- ../../../../../shared/data/coil100
objects:
  lemon:
  - ../../../../../shared/data/coil100/obj047/
turns:
- say: please you remember, this is lemon
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj047/000.png
  - ../../../../../shared/data/coil100/obj047/120.png
  expect:
    learned:
    - lemon
- say: what this is?
  view: ../../../../../shared/data/coil100/obj047/240.png
  expect:
    intent: query
    answer: lemon
