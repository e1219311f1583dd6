name: "mixed up, said without a name: the answered object and the other one swap"
# Written in session 22 (issue 23, kind 'swap'): "you mixed them up" names neither object;
# the two are the one the robot just answered and the other one taught before it. No
# 'objects' map: no label may ever hold views of two objects.
requires:
- ../../../../../shared/data/coil100
turns:
- say: this is a lemon
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj002/000.png
  - ../../../../../shared/data/coil100/obj002/120.png
  expect:
    learned: [lemon]
- say: and this one's the lime
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj031/000.png
  - ../../../../../shared/data/coil100/obj031/120.png
  expect:
    learned: [lime]
- say: what's this one
  view: ../../../../../shared/data/coil100/obj031/240.png
  expect:
    intent: query
    answer: lime
- say: oh you mixed them up
  expect:
    intent: deny
    knows: [lemon, lime]
    reply: "wrong way round|mixed them up"
- say: so what is this?
  view: ../../../../../shared/data/coil100/obj031/300.png
  expect:
    intent: query
    answer: lemon
- say: and this?
  view: ../../../../../shared/data/coil100/obj002/240.png
  expect:
    intent: query
    answer: lime
