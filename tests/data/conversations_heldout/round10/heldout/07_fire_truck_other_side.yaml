# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   PASS
name: a fire truck shown once, then its other side; a racing car; both asked side on
requires:
- ../../../../../../shared/data/coil100
objects:
  fire truck:
  - ../../../../../../shared/data/coil100/obj019/
  racing car:
  - ../../../../../../shared/data/coil100/obj008/
turns:
- say: this is my fire truck
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj019/000.png
  expect:
    learned:
    - fire truck
- say: and here's the other side
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj019/180.png
  expect:
    knows:
    - fire truck
    not_knows:
    - other side
- say: and this is a racing car
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj008/000.png
  - ../../../../../../shared/data/coil100/obj008/180.png
  expect:
    learned:
    - racing car
- say: what's this
  view: ../../../../../../shared/data/coil100/obj019/090.png
  expect:
    answer: fire truck
- say: and this one
  view: ../../../../../../shared/data/coil100/obj008/090.png
  expect:
    answer: racing car
