name: one of several is named in the singular
requires:
- ../../../../../shared/data/coil100
objects:
  shoe:
  - ../../../../../shared/data/coil100/obj020/
turns:
- say: it is one of my shoes
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj020/000.png
  - ../../../../../shared/data/coil100/obj020/120.png
  expect:
    learned:
    - shoe
    not_knows:
    - shoes
