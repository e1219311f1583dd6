name: '"cancel that" takes the last teach back'
requires:
- ../../../../../shared/data/coil100
objects:
  bottle:
  - ../../../../../shared/data/coil100/obj013/
  lamp:
  - ../../../../../shared/data/coil100/obj070/
turns:
- say: this is a bottle
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj013/000.png
  - ../../../../../shared/data/coil100/obj013/120.png
  expect:
    learned:
    - bottle
- say: this is a lamp
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj070/000.png
  - ../../../../../shared/data/coil100/obj070/120.png
  expect:
    learned:
    - lamp
- say: cancel that please
  expect:
    not_knows:
    - lamp
    knows:
    - bottle
