name: a possessor is not part of the name
requires:
- ../../../../../shared/data/coil100
objects:
  football:
  - ../../../../../shared/data/coil100/obj030/
turns:
- say: that's my brother's football
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj030/000.png
  - ../../../../../shared/data/coil100/obj030/120.png
  expect:
    learned:
    - football
- say: what's this?
  view: ../../../../../shared/data/coil100/obj030/240.png
  expect:
    answer: football
