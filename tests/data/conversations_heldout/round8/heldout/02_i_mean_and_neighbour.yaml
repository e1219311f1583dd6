name: a cup-I-mean-mug repair, a remark about the neighbour with nothing shown, a second cup
requires:
- ../../../../../../shared/data/coil100
objects:
  mug:
  - ../../../../../../shared/data/coil100/obj016/
  espresso cup:
  - ../../../../../../shared/data/coil100/obj010/
turns:
- say: this is a cup i mean a mug
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj016/000.png
  - ../../../../../../shared/data/coil100/obj016/120.png
  expect:
    learned:
    - mug
    not_knows:
    - cup
- say: oh that's my neighbour at the window
  expect:
    state: idle
    not_knows:
    - neighbour
- say: and this one is an espresso cup
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj010/000.png
  - ../../../../../../shared/data/coil100/obj010/120.png
  expect:
    learned:
    - espresso cup
- say: what's this
  view: ../../../../../../shared/data/coil100/obj016/240.png
  expect:
    answer: mug
- say: and this
  view: ../../../../../../shared/data/coil100/obj010/240.png
  expect:
    answer: espresso cup
