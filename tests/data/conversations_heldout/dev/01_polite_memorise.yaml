name: a polite request to memorise, then a plain question
requires:
- ../../../../../shared/data/coil100
objects:
  teapot:
  - ../../../../../shared/data/coil100/obj012/
turns:
- say: would you memorise this, it's a teapot
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj012/000.png
  - ../../../../../shared/data/coil100/obj012/120.png
  expect:
    learned:
    - teapot
- say: what is it?
  view: ../../../../../shared/data/coil100/obj012/240.png
  expect:
    intent: query
    answer: teapot
