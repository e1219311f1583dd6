name: talk about a person while holding something teaches nothing
requires:
- ../../../../../shared/data/coil100
objects:
  teddy bear:
  - ../../../../../shared/data/coil100/obj052/
turns:
- say: that's my sister on the phone
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj052/000.png
  - ../../../../../shared/data/coil100/obj052/120.png
  expect:
    learned: []
    not_knows:
    - sister
    - sister on the phone
- say: this is a teddy bear
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj052/000.png
  - ../../../../../shared/data/coil100/obj052/120.png
  expect:
    learned:
    - teddy bear
