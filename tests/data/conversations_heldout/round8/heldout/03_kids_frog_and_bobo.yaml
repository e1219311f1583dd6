name: a child teaches a frog and a bear called Bobo, asks for a biscuit while holding Bobo
requires:
- ../../../../../../shared/data/coil100
objects:
  frog:
  - ../../../../../../shared/data/coil100/obj028/
  bobo:
  - ../../../../../../shared/data/coil100/obj052/
turns:
- say: look robot a frog
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj028/000.png
  - ../../../../../../shared/data/coil100/obj028/120.png
  expect:
    learned:
    - frog
- say: his name is Bobo
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj052/000.png
  - ../../../../../../shared/data/coil100/obj052/120.png
  expect:
    learned:
    - bobo
- say: mummy can i have a biscuit
  view: ../../../../../../shared/data/coil100/obj052/060.png
  expect:
    not_knows:
    - biscuit
- say: is this the frog?
  view: ../../../../../../shared/data/coil100/obj028/240.png
  expect:
    intent: verify
    answer: frog
- say: and who is this
  view: ../../../../../../shared/data/coil100/obj052/240.png
  expect:
    answer: bobo
