name: an afterthought after the name is not the name
requires:
- ../../../../../shared/data/coil100
objects:
  kettle:
  - ../../../../../shared/data/coil100/obj060/
turns:
- say: this is a kettle. an old one, mind you
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj060/000.png
  - ../../../../../shared/data/coil100/obj060/120.png
  expect:
    learned:
    - kettle
    not_knows:
    - old one
    - one
- say: what is this?
  view: ../../../../../shared/data/coil100/obj060/240.png
  expect:
    answer: kettle
