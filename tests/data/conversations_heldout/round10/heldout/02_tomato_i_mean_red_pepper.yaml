# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   PASS
name: a tomato-I-mean-red-pepper repair, then a green pepper, both asked
requires:
- ../../../../../../shared/data/coil100
objects:
  red pepper:
  - ../../../../../../shared/data/coil100/obj063/
  green pepper:
  - ../../../../../../shared/data/coil100/obj082/
turns:
- say: this is a tomato, i mean a red pepper
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj063/000.png
  - ../../../../../../shared/data/coil100/obj063/120.png
  expect:
    learned:
    - red pepper
    not_knows:
    - tomato
- say: and this one's a green pepper
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj082/000.png
  - ../../../../../../shared/data/coil100/obj082/120.png
  expect:
    learned:
    - green pepper
- say: um what's this
  view: ../../../../../../shared/data/coil100/obj063/240.png
  expect:
    answer: red pepper
- say: and this
  view: ../../../../../../shared/data/coil100/obj082/240.png
  expect:
    answer: green pepper
