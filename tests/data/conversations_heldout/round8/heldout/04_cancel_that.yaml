name: a strawberry, then a green pepper taught by a wrong name, cancelled and taught again
requires:
- ../../../../../../shared/data/coil100
objects:
  strawberry:
  - ../../../../../../shared/data/coil100/obj075/
  green pepper:
  - ../../../../../../shared/data/coil100/obj082/
  apple:
  - ../../../../../../shared/data/coil100/obj082/
turns:
- say: this is a strawberry
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj075/000.png
  - ../../../../../../shared/data/coil100/obj075/120.png
  expect:
    learned:
    - strawberry
- say: and this is an apple
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj082/000.png
  - ../../../../../../shared/data/coil100/obj082/120.png
  expect:
    learned:
    - apple
- say: oops cancel that
  expect:
    not_knows:
    - apple
    knows:
    - strawberry
- say: this is a green pepper
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj082/000.png
  - ../../../../../../shared/data/coil100/obj082/120.png
  expect:
    learned:
    - green pepper
- say: what is it
  view: ../../../../../../shared/data/coil100/obj075/240.png
  expect:
    answer: strawberry
- say: and this
  view: ../../../../../../shared/data/coil100/obj082/240.png
  expect:
    answer: green pepper
