# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   FAIL (turn 2: expected to learn ['cinnamon'], learned []; turn 4: expected answer 'cinnamon',
#   got 'milk jug')
name: 'a non-native speaker: a milk jug without article, cinnamon with a ''how you say'''
requires:
- ../../../../../../shared/data/coil100
objects:
  milk jug:
  - ../../../../../../shared/data/coil100/obj097/
  cinnamon:
  - ../../../../../../shared/data/coil100/obj039/
turns:
- say: this one is milk jug
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj097/000.png
  - ../../../../../../shared/data/coil100/obj097/120.png
  expect:
    learned:
    - milk jug
- say: and this, how you say, cinnamon
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj039/000.png
  - ../../../../../../shared/data/coil100/obj039/120.png
  expect:
    learned:
    - cinnamon
- say: what it is this
  view: ../../../../../../shared/data/coil100/obj097/240.png
  expect:
    answer: milk jug
- say: and this one
  view: ../../../../../../shared/data/coil100/obj039/240.png
  expect:
    answer: cinnamon
