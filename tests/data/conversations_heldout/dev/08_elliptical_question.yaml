name: an elliptical question about another side
requires:
- ../../../../../shared/data/coil100
objects:
  box:
  - ../../../../../shared/data/coil100/obj009/
turns:
- say: this is a box
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj009/000.png
  - ../../../../../shared/data/coil100/obj009/120.png
  expect:
    learned:
    - box
- say: how about from the back?
  view: ../../../../../shared/data/coil100/obj009/180.png
  expect:
    intent: query
    answer: box
