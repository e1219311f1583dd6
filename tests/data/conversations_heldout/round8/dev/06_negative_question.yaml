name: an onion and a pear, then a negative tag question about the onion
requires:
- ../../../../../../shared/data/coil100
objects:
  onion:
  - ../../../../../../shared/data/coil100/obj002/
  pear:
  - ../../../../../../shared/data/coil100/obj083/
turns:
- say: this is an onion
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj002/000.png
  - ../../../../../../shared/data/coil100/obj002/120.png
  expect:
    learned:
    - onion
- say: and this is a pear
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj083/000.png
  - ../../../../../../shared/data/coil100/obj083/120.png
  expect:
    learned:
    - pear
- say: this isn't the pear, is it?
  view: ../../../../../../shared/data/coil100/obj002/240.png
  expect:
    intent: verify
    answer: onion
    knows:
    - onion
    - pear
- say: what's this one
  view: ../../../../../../shared/data/coil100/obj083/240.png
  expect:
    answer: pear
