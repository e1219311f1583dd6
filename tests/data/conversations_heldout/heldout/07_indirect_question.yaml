name: an indirect question about what is held
requires:
- ../../../../../shared/data/coil100
objects:
  strawberry:
  - ../../../../../shared/data/coil100/obj017/
turns:
- say: this is a strawberry
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj017/000.png
  - ../../../../../shared/data/coil100/obj017/120.png
  expect:
    learned:
    - strawberry
- say: any guess what I'm holding?
  view: ../../../../../shared/data/coil100/obj017/240.png
  expect:
    intent: query
    answer: strawberry
