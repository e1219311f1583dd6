name: "the wrong way round: a mix-up relabels both objects"
# Written in session 22 for issue 23's item on kind 'swap'. The person names two objects the
# wrong way round, the robot answers by what it was told, the person says so: both objects
# are relabelled (the memory's relabel), so that each name holds one object's views again.
# No 'objects' map: the invariant is that no label ever holds views of two objects (learning
# only the answered view as the kettle would put both objects under 'kettle').
requires:
- ../../../../../shared/data/coil100
turns:
- say: this is the mug
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj002/000.png
  - ../../../../../shared/data/coil100/obj002/120.png
  expect:
    learned: [mug]
- say: and this one is the kettle
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj031/000.png
  - ../../../../../shared/data/coil100/obj031/120.png
  expect:
    learned: [kettle]
- say: what's this?
  view: ../../../../../shared/data/coil100/obj002/240.png
  expect:
    intent: query
    answer: mug
- say: you've got those two the wrong way round, this is the kettle
  expect:
    intent: correct
    knows: [kettle, mug]
    reply: "wrong way round|mixed them up"
- say: so what is this one?
  view: ../../../../../shared/data/coil100/obj002/300.png
  expect:
    intent: query
    answer: kettle
- say: and this?
  view: ../../../../../shared/data/coil100/obj031/240.png
  expect:
    intent: query
    answer: mug
