# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   PASS
name: a stapler and a telephone; the stapler forgotten by name; the telephone still known
requires:
- ../../../../../../shared/data/coil100
objects:
  stapler:
  - ../../../../../../shared/data/coil100/obj068/
  telephone:
  - ../../../../../../shared/data/coil100/obj060/
turns:
- say: right, this is a stapler
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj068/000.png
  - ../../../../../../shared/data/coil100/obj068/120.png
  expect:
    learned:
    - stapler
- say: and this is the telephone
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj060/000.png
  - ../../../../../../shared/data/coil100/obj060/120.png
  expect:
    learned:
    - telephone
- say: please forget the stapler
  expect:
    not_knows:
    - stapler
    knows:
    - telephone
- say: what's this
  view: ../../../../../../shared/data/coil100/obj060/240.png
  expect:
    answer: telephone
