name: 'an elderly person, politely: a milk jug and a teacup, asks again and confirms'
requires:
- ../../../../../../shared/data/coil100
objects:
  milk jug:
  - ../../../../../../shared/data/coil100/obj097/
  teacup:
  - ../../../../../../shared/data/coil100/obj089/
turns:
- say: hello dear
  expect:
    state: idle
- say: would you be so kind as to remember this, it is a milk jug
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj097/000.png
  - ../../../../../../shared/data/coil100/obj097/120.png
  expect:
    learned:
    - milk jug
- say: lovely. and this is my teacup
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj089/000.png
  - ../../../../../../shared/data/coil100/obj089/120.png
  expect:
    learned:
    - teacup
- say: now what was this one again?
  view: ../../../../../../shared/data/coil100/obj097/240.png
  expect:
    intent: query
    answer: milk jug
- say: yes that's right, clever thing
  expect:
    knows:
    - milk jug
    - teacup
