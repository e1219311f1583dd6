name: the person calls a red pepper a tomato and corrects it at once
requires:
- ../../../../../../shared/data/coil100
objects:
  red pepper:
  - ../../../../../../shared/data/coil100/obj063/
  tomato:
  - ../../../../../../shared/data/coil100/obj063/
turns:
- say: this is a tomato
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj063/000.png
  - ../../../../../../shared/data/coil100/obj063/120.png
  expect:
    learned:
    - tomato
- say: no wait, it's a red pepper
  expect:
    knows:
    - red pepper
    not_knows:
    - tomato
- say: what is this?
  view: ../../../../../../shared/data/coil100/obj063/240.png
  expect:
    answer: red pepper
