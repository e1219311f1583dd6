name: a fire engine, then asked from other sides in short follow-ups
requires:
- ../../../../../../shared/data/coil100
objects:
  fire engine:
  - ../../../../../../shared/data/coil100/obj019/
turns:
- say: this is a fire engine
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj019/000.png
  - ../../../../../../shared/data/coil100/obj019/090.png
  expect:
    learned:
    - fire engine
- say: what's this
  view: ../../../../../../shared/data/coil100/obj019/180.png
  expect:
    answer: fire engine
- say: how about now?
  view: ../../../../../../shared/data/coil100/obj019/270.png
  expect:
    intent: query
    answer: fire engine
- say: and from this side
  view: ../../../../../../shared/data/coil100/obj019/320.png
  expect:
    answer: fire engine
