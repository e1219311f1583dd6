name: "mixed up, said right after teaching: both objects relabelled"
# Written in session 22 (issue 23, kind 'swap'): the person notices the mix-up right after
# teaching the second object, before any question; the correction of the last teach swaps the
# two names. No 'objects' map: no label may ever hold views of two objects.
requires:
- ../../../../../shared/data/coil100
turns:
- say: ok this is my mug
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj045/000.png
  - ../../../../../shared/data/coil100/obj045/120.png
  expect:
    learned: [mug]
- say: this is my kettle
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj060/000.png
  - ../../../../../shared/data/coil100/obj060/120.png
  expect:
    learned: [kettle]
- say: oh no I mixed them up, this one is the mug
  expect:
    intent: correct
    knows: [kettle, mug]
    reply: "wrong way round|mixed them up"
- say: what is this?
  view: ../../../../../shared/data/coil100/obj060/240.png
  expect:
    intent: query
    answer: mug
- say: and this one?
  view: ../../../../../shared/data/coil100/obj045/240.png
  expect:
    intent: query
    answer: kettle
