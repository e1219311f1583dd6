name: a coke can with an afterthought, an idiom while holding it, a second can
requires:
- ../../../../../../shared/data/coil100
objects:
  coke can:
  - ../../../../../../shared/data/coil100/obj062/
  lemonade can:
  - ../../../../../../shared/data/coil100/obj093/
turns:
- say: this is a coke can. my husband's, not mine
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj062/000.png
  - ../../../../../../shared/data/coil100/obj062/120.png
  expect:
    learned:
    - coke can
- say: honestly it's not my cup of tea
  view: ../../../../../../shared/data/coil100/obj062/060.png
  expect:
    not_knows:
    - cup of tea
    - tea
    - cup
- say: and that's a lemonade can
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj093/000.png
  - ../../../../../../shared/data/coil100/obj093/120.png
  expect:
    learned:
    - lemonade can
- say: which one is this
  view: ../../../../../../shared/data/coil100/obj062/240.png
  expect:
    answer: coke can
