name: a backchannel after a right answer is a yes
requires:
- ../../../../../shared/data/coil100
objects:
  kettle:
  - ../../../../../shared/data/coil100/obj060/
turns:
- say: this is a kettle
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj060/000.png
  - ../../../../../shared/data/coil100/obj060/120.png
  expect:
    learned:
    - kettle
- say: what is this?
  view: ../../../../../shared/data/coil100/obj060/240.png
  expect:
    answer: kettle
- say: mm-hm
  expect:
    intent: confirm
    knows:
    - kettle
