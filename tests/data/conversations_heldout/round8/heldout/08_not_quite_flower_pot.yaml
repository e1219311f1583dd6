name: 'a vase, then a different pot the robot can only call a vase: ''not quite, it''s a flower pot'''
requires:
- ../../../../../../shared/data/coil100
objects:
  vase:
  - ../../../../../../shared/data/coil100/obj030/
  flower pot:
  - ../../../../../../shared/data/coil100/obj058/
turns:
- say: this is a vase
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj030/000.png
  - ../../../../../../shared/data/coil100/obj030/120.png
  expect:
    learned:
    - vase
- say: what do you think this is
  view: ../../../../../../shared/data/coil100/obj058/000.png
  expect:
    intent: query
- say: not quite, it's a flower pot
  expect:
    knows:
    - flower pot
    - vase
- say: and this?
  view: ../../../../../../shared/data/coil100/obj058/240.png
  expect:
    answer: flower pot
- say: and this one
  view: ../../../../../../shared/data/coil100/obj030/240.png
  expect:
    answer: vase
