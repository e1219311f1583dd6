name: non-native office worker teaches a stapler and a telephone, then has the stapler forgotten
requires:
- ../../../../../../shared/data/coil100
objects:
  stapler:
  - ../../../../../../shared/data/coil100/obj068/
  telephone:
  - ../../../../../../shared/data/coil100/obj060/
turns:
- say: this thing name is stapler
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj068/000.png
  - ../../../../../../shared/data/coil100/obj068/120.png
  expect:
    learned:
    - stapler
- say: and this is telephone
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj060/000.png
  - ../../../../../../shared/data/coil100/obj060/120.png
  expect:
    learned:
    - telephone
- say: what is this?
  view: ../../../../../../shared/data/coil100/obj060/240.png
  expect:
    answer: telephone
- say: good. please you forget the stapler
- say: 'yes'
  expect:
    knows:
    - telephone
    not_knows:
    - stapler
