name: 'introducing a person with nothing shown: nothing learned, nothing asked'
requires:
- ../../../../../shared/data/coil100
objects:
  lemon:
  - ../../../../../shared/data/coil100/obj047/
turns:
- say: this is my colleague, Sam
  expect:
    learned: []
    state: idle
- say: and this is a lemon
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj047/000.png
  - ../../../../../shared/data/coil100/obj047/120.png
  expect:
    learned:
    - lemon
