name: a lucky cat and a toy cat called Kitty, what it knows, then Kitty forgotten
requires:
- ../../../../../../shared/data/coil100
objects:
  lucky cat:
  - ../../../../../../shared/data/coil100/obj014/
  kitty:
  - ../../../../../../shared/data/coil100/obj017/
turns:
- say: here we have a lucky cat
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj014/000.png
  - ../../../../../../shared/data/coil100/obj014/120.png
  expect:
    learned:
    - lucky cat
- say: and this is Kitty
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj017/000.png
  - ../../../../../../shared/data/coil100/obj017/120.png
  expect:
    learned:
    - kitty
- say: so what do you know now
  expect:
    intent: list
    reply: kitty
- say: please forget kitty
- say: 'yes'
  expect:
    not_knows:
    - kitty
    knows:
    - lucky cat
