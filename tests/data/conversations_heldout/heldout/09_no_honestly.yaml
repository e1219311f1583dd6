name: '"no, honestly, it''s a Y" corrects the last teach'
requires:
- ../../../../../shared/data/coil100
objects:
  goose:
  - ../../../../../shared/data/coil100/obj003/
  duck:
  - ../../../../../shared/data/coil100/obj003/
turns:
- say: this is a goose
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj003/000.png
  - ../../../../../shared/data/coil100/obj003/120.png
  expect:
    learned:
    - goose
- say: no, honestly, it's a duck
  expect:
    knows:
    - duck
    not_knows:
    - goose
