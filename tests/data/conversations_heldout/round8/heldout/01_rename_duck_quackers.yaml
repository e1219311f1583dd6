name: a child's bath duck, renamed with a proper name, then asked
requires:
- ../../../../../../shared/data/coil100
objects:
  quackers:
  - ../../../../../../shared/data/coil100/obj074/
  rubber duck:
  - ../../../../../../shared/data/coil100/obj074/
turns:
- say: look robot a rubber duck
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj074/000.png
  - ../../../../../../shared/data/coil100/obj074/120.png
  expect:
    learned:
    - rubber duck
- say: call the duck quackers from now on
- say: 'yes'
- say: who is this?
  view: ../../../../../../shared/data/coil100/obj074/240.png
  expect:
    answer: quackers
    knows:
    - quackers
    not_knows:
    - rubber duck
