name: 'office: the glue, a phone call with nothing shown, the stapler with an afterthought'
requires:
- ../../../../../../shared/data/coil100
objects:
  glue:
  - ../../../../../../shared/data/coil100/obj033/
  stapler:
  - ../../../../../../shared/data/coil100/obj068/
turns:
- say: here's the glue
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj033/000.png
  - ../../../../../../shared/data/coil100/obj033/120.png
  expect:
    learned:
    - glue
- say: hang on. hello? yes it's me, i'll call you back
  expect:
    state: idle
- say: that's my stapler, don't let anyone take it
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj068/000.png
  - ../../../../../../shared/data/coil100/obj068/120.png
  expect:
    learned:
    - stapler
- say: what is this
  view: ../../../../../../shared/data/coil100/obj033/240.png
  expect:
    answer: glue
