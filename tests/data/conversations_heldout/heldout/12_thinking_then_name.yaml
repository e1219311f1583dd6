name: thinking aloud while showing, then the name
requires:
- ../../../../../shared/data/coil100
objects:
  orange:
  - ../../../../../shared/data/coil100/obj080/
turns:
- say: give me a moment
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj080/000.png
  - ../../../../../shared/data/coil100/obj080/120.png
  expect:
    learned: []
- say: an orange
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj080/000.png
  - ../../../../../shared/data/coil100/obj080/120.png
  expect:
    learned:
    - orange
