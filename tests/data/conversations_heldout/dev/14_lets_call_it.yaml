name: 'a rename with a proper name: "let''s call the bear Teddy"'
requires:
- ../../../../../shared/data/coil100
objects:
  bear:
  - ../../../../../shared/data/coil100/obj052/
  teddy:
  - ../../../../../shared/data/coil100/obj052/
turns:
- say: this is a bear
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj052/000.png
  - ../../../../../shared/data/coil100/obj052/120.png
  expect:
    learned:
    - bear
- say: let's call the bear Teddy
  expect:
    knows:
    - teddy
    not_knows:
    - bear
- say: what is this?
  view: ../../../../../shared/data/coil100/obj052/240.png
  expect:
    answer: teddy
