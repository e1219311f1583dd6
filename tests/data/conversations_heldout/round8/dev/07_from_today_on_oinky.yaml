name: a piggy bank renamed with a 'from today on' frame
requires:
- ../../../../../../shared/data/coil100
objects:
  oinky:
  - ../../../../../../shared/data/coil100/obj048/
  piggy bank:
  - ../../../../../../shared/data/coil100/obj048/
turns:
- say: this is a piggy bank
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj048/000.png
  - ../../../../../../shared/data/coil100/obj048/120.png
  expect:
    learned:
    - piggy bank
- say: from today on the piggy bank is called oinky
- say: 'yes'
- say: what is this?
  view: ../../../../../../shared/data/coil100/obj048/240.png
  expect:
    answer: oinky
    not_knows:
    - piggy bank
