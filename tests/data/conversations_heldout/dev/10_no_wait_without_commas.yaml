name: a repair said without punctuation
requires:
- ../../../../../shared/data/coil100
objects:
  bowl:
  - ../../../../../shared/data/coil100/obj041/
  plate: []
turns:
- say: it's a plate no wait a bowl
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj041/000.png
  - ../../../../../shared/data/coil100/obj041/120.png
  expect:
    learned:
    - bowl
    not_knows:
    - plate
    - plate no wait a bowl
