name: 'non-native English: a sandwich, more of it from the other side, a hamburger'
requires:
- ../../../../../../shared/data/coil100
objects:
  sandwich:
  - ../../../../../../shared/data/coil100/obj053/
  hamburger:
  - ../../../../../../shared/data/coil100/obj073/
turns:
- say: please you remember, this is sandwich
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj053/000.png
  - ../../../../../../shared/data/coil100/obj053/090.png
  expect:
    learned:
    - sandwich
- say: this also sandwich, other side
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj053/180.png
  expect:
    knows:
    - sandwich
    not_knows:
    - other side
- say: and this one hamburger
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj073/000.png
  - ../../../../../../shared/data/coil100/obj073/120.png
  expect:
    learned:
    - hamburger
- say: what is?
  view: ../../../../../../shared/data/coil100/obj073/240.png
  expect:
    answer: hamburger
