name: the list asked in other words
requires:
- ../../../../../shared/data/coil100
objects:
  mug:
  - ../../../../../shared/data/coil100/obj010/
  pear:
  - ../../../../../shared/data/coil100/obj025/
turns:
- say: this is a mug
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj010/000.png
  - ../../../../../shared/data/coil100/obj010/120.png
  expect:
    learned:
    - mug
- say: this is a pear
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj025/000.png
  - ../../../../../shared/data/coil100/obj025/120.png
  expect:
    learned:
    - pear
- say: tell me all the things you know
  expect:
    intent: list
    reply: pear
