name: asking what it can recognise lists what it knows
requires:
- ../../../../../shared/data/coil100
objects:
  banana:
  - ../../../../../shared/data/coil100/obj011/
  orange:
  - ../../../../../shared/data/coil100/obj080/
turns:
- say: this is a banana
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj011/000.png
  - ../../../../../shared/data/coil100/obj011/120.png
  expect:
    learned:
    - banana
- say: this is an orange
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj080/000.png
  - ../../../../../shared/data/coil100/obj080/120.png
  expect:
    learned:
    - orange
- say: what can you recognise?
  expect:
    intent: list
    reply: banana
