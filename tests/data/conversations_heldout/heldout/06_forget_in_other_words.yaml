name: forgetting in other words
requires:
- ../../../../../shared/data/coil100
objects:
  mug:
  - ../../../../../shared/data/coil100/obj010/
  banana:
  - ../../../../../shared/data/coil100/obj011/
turns:
- say: this is a mug
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj010/000.png
  - ../../../../../shared/data/coil100/obj010/120.png
  expect:
    learned:
    - mug
- say: this is a banana
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj011/000.png
  - ../../../../../shared/data/coil100/obj011/120.png
  expect:
    learned:
    - banana
- say: please erase the mug from memory
  expect:
    not_knows:
    - mug
    knows:
    - banana
