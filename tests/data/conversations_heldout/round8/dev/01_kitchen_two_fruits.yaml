name: 'kitchen: a pear and a tomato, a remark about lunch while holding the pear, then both asked'
requires:
- ../../../../../../shared/data/coil100
objects:
  pear:
  - ../../../../../../shared/data/coil100/obj083/
  tomato:
  - ../../../../../../shared/data/coil100/obj004/
turns:
- say: um this is a pear
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj083/000.png
  - ../../../../../../shared/data/coil100/obj083/120.png
  expect:
    learned:
    - pear
- say: it's nearly lunchtime
  view: ../../../../../../shared/data/coil100/obj083/060.png
  expect:
    not_knows:
    - lunchtime
- say: and this one is a tomato
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj004/000.png
  - ../../../../../../shared/data/coil100/obj004/120.png
  expect:
    learned:
    - tomato
- say: what's this then
  view: ../../../../../../shared/data/coil100/obj083/240.png
  expect:
    intent: query
    answer: pear
- say: and this one?
  view: ../../../../../../shared/data/coil100/obj004/240.png
  expect:
    intent: query
    answer: tomato
