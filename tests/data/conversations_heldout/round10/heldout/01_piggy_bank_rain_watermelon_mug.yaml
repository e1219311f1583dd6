# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   PASS
name: a piggy bank, a remark about the rain with nothing shown, a watermelon mug
requires:
- ../../../../../../shared/data/coil100
objects:
  piggy bank:
  - ../../../../../../shared/data/coil100/obj048/
  watermelon mug:
  - ../../../../../../shared/data/coil100/obj043/
turns:
- say: this is my piggy bank
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj048/000.png
  - ../../../../../../shared/data/coil100/obj048/120.png
  expect:
    learned:
    - piggy bank
- say: ugh it's raining again
  expect:
    state: idle
    not_knows:
    - rain
- say: and this is the watermelon mug
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj043/000.png
  - ../../../../../../shared/data/coil100/obj043/120.png
  expect:
    learned:
    - watermelon mug
- say: what's this
  view: ../../../../../../shared/data/coil100/obj048/240.png
  expect:
    answer: piggy bank
- say: and this one
  view: ../../../../../../shared/data/coil100/obj043/240.png
  expect:
    answer: watermelon mug
