name: '"scrap that" takes the last teach back'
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
- say: this is a plum
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj081/000.png
  - ../../../../../shared/data/coil100/obj081/120.png
  expect:
    learned:
    - plum
- say: scrap that
  expect:
    not_knows:
    - plum
    knows:
    - pear
