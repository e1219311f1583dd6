name: a non-native question after teaching
requires:
- ../../../../../shared/data/coil100
objects:
  saucepan:
  - ../../../../../shared/data/coil100/obj020/
turns:
- say: this is a saucepan
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj020/000.png
  - ../../../../../shared/data/coil100/obj020/120.png
  expect:
    learned:
    - saucepan
- say: how do you call this?
  view: ../../../../../shared/data/coil100/obj020/240.png
  expect:
    intent: query
    answer: saucepan
