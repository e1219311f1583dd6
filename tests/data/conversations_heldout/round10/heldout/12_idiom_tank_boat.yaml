# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   PASS
name: a toy tank with an afterthought, an idiom with an object word, a boat
requires:
- ../../../../../../shared/data/coil100
objects:
  tank:
  - ../../../../../../shared/data/coil100/obj037/
  boat:
  - ../../../../../../shared/data/coil100/obj042/
turns:
- say: this is a tank, a toy one of course
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj037/000.png
  - ../../../../../../shared/data/coil100/obj037/120.png
  expect:
    learned:
    - tank
- say: well that's another kettle of fish
  expect:
    state: idle
    not_knows:
    - kettle of fish
    - kettle
- say: and this is my boat
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj042/000.png
  - ../../../../../../shared/data/coil100/obj042/120.png
  expect:
    learned:
    - boat
- say: what's that
  view: ../../../../../../shared/data/coil100/obj037/240.png
  expect:
    answer: tank
- say: and this
  view: ../../../../../../shared/data/coil100/obj042/240.png
  expect:
    answer: boat
