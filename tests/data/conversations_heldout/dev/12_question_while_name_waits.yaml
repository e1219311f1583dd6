name: a question while a name waits for its object
requires:
- ../../../../../shared/data/coil100
objects:
  kettle:
  - ../../../../../shared/data/coil100/obj060/
turns:
- say: this is a kettle
  expect:
    state: awaiting_view
- say: hmm, what have you learnt till now?
  expect:
    intent: list
    learned: []
- interaction: show
  views:
  - ../../../../../shared/data/coil100/obj060/000.png
  - ../../../../../shared/data/coil100/obj060/120.png
  expect:
    learned:
    - kettle
