name: '"and the X" as the next teach of a row'
requires:
- ../../../../../shared/data/coil100
objects:
  pear:
  - ../../../../../shared/data/coil100/obj025/
  plum:
  - ../../../../../shared/data/coil100/obj081/
turns:
- say: this is a pear
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj025/000.png
  - ../../../../../shared/data/coil100/obj025/120.png
  expect:
    learned:
    - pear
- say: and the plum
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj081/000.png
  - ../../../../../shared/data/coil100/obj081/120.png
  expect:
    learned:
    - plum
- say: what is this?
  view: ../../../../../shared/data/coil100/obj081/240.png
  expect:
    answer: plum
