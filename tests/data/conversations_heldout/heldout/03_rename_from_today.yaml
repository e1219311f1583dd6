name: a rename said with a 'from now on' frame
requires:
- ../../../../../shared/data/coil100
objects:
  cat:
  - ../../../../../shared/data/coil100/obj017/
  tom:
  - ../../../../../shared/data/coil100/obj017/
turns:
- say: this is a cat
  interaction: show
  views:
  - ../../../../../shared/data/coil100/obj017/000.png
  - ../../../../../shared/data/coil100/obj017/120.png
  expect:
    learned:
    - cat
- say: from now on the cat is called Tom
  expect:
    knows:
    - tom
    not_knows:
    - cat
- say: what is this?
  view: ../../../../../shared/data/coil100/obj017/240.png
  expect:
    answer: tom
