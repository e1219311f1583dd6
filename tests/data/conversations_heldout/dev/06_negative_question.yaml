name: a negative question is a question, not a denial
requires:
- ../../../../../shared/data/coil100
objects:
  kettle:
  - ../../../../../shared/data/coil100/obj060/
  teapot:
  - ../../../../../shared/data/coil100/obj012/
turns:
- say: this is a kettle
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj060/000.png
  - ../../../../../shared/data/coil100/obj060/120.png
  expect:
    learned:
    - kettle
- say: this is a teapot
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj012/000.png
  - ../../../../../shared/data/coil100/obj012/120.png
  expect:
    learned:
    - teapot
- say: this isn't the teapot, is it?
  view: ../../../../../shared/data/coil100/obj060/240.png
  expect:
    intent: verify
    label: teapot
    learned: []
    knows:
    - kettle
    - teapot
