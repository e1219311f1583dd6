name: a toy taught by its proper name
requires:
- ../../../../../shared/data/coil100
objects:
  quackers:
  - ../../../../../shared/data/coil100/obj003/
turns:
- say: this is Quackers
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj003/000.png
  - ../../../../../shared/data/coil100/obj003/120.png
  expect:
    learned:
    - quackers
- say: who is this?
  view: ../../../../../shared/data/coil100/obj003/240.png
  expect:
    answer: quackers
