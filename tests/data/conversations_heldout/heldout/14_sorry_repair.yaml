name: '"a Y, sorry, a Z": the repaired name wins'
requires:
- ../../../../../shared/data/coil100
objects:
  cup:
  - ../../../../../shared/data/coil100/obj005/
  mug: []
turns:
- say: a mug, sorry, a cup
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj005/000.png
  - ../../../../../shared/data/coil100/obj005/120.png
  expect:
    learned:
    - cup
    not_knows:
    - mug
- say: what is this?
  view: ../../../../../shared/data/coil100/obj005/240.png
  expect:
    answer: cup
