# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   FAIL (turn 4: expected answer 'mister whiskers', got None; turn 5: expected answer 'pumpkin',
#   got None)
name: a child names two toys with pet names, asks mummy for pizza in between, asks who they are
requires:
- ../../../../../../shared/data/coil100
objects:
  mister whiskers:
  - ../../../../../../shared/data/coil100/obj017/
  pumpkin:
  - ../../../../../../shared/data/coil100/obj052/
turns:
- say: this is mister whiskers
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj017/000.png
  - ../../../../../../shared/data/coil100/obj017/120.png
  expect:
    learned:
    - mister whiskers
- say: mummy can we have pizza later
  expect:
    state: idle
    not_knows:
    - pizza
- say: and this is pumpkin
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj052/000.png
  - ../../../../../../shared/data/coil100/obj052/120.png
  expect:
    learned:
    - pumpkin
- say: who is this
  view: ../../../../../../shared/data/coil100/obj017/240.png
  expect:
    answer: mister whiskers
- say: and who's that
  view: ../../../../../../shared/data/coil100/obj052/240.png
  expect:
    answer: pumpkin
