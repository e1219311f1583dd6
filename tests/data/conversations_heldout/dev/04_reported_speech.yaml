name: a name given in reported speech
requires:
- ../../../../../shared/data/coil100
objects:
  gizmo:
  - ../../../../../shared/data/coil100/obj040/
turns:
- say: my son calls it a gizmo
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj040/000.png
  - ../../../../../shared/data/coil100/obj040/120.png
  expect:
    learned:
    - gizmo
- say: what is it again?
  view: ../../../../../shared/data/coil100/obj040/240.png
  expect:
    answer: gizmo
