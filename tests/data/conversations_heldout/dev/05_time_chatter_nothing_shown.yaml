name: 'the time, said with nothing shown: nothing learned, nothing asked'
requires:
- ../../../../../shared/data/coil100
objects:
  pear:
  - ../../../../../shared/data/coil100/obj025/
turns:
- say: it's nearly ten
  expect:
    learned: []
    state: idle
- say: this is a pear
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj025/000.png
  - ../../../../../shared/data/coil100/obj025/120.png
  expect:
    learned:
    - pear
