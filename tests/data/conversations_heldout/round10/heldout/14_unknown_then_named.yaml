# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   PASS
name: a yoyo; an untaught object asked about, then named without showing it again
requires:
- ../../../../../../shared/data/coil100
objects:
  yoyo:
  - ../../../../../../shared/data/coil100/obj034/
  lemon squeezer:
  - ../../../../../../shared/data/coil100/obj021/
turns:
- say: this is the yoyo
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj034/000.png
  - ../../../../../../shared/data/coil100/obj034/120.png
  expect:
    learned:
    - yoyo
- say: and what about this one?
  view: ../../../../../../shared/data/coil100/obj021/000.png
  expect:
    knows:
    - yoyo
    not_knows:
    - lemon squeezer
- say: it's a lemon squeezer
  expect:
    knows:
    - lemon squeezer
    - yoyo
- say: what is this
  view: ../../../../../../shared/data/coil100/obj021/020.png
  expect:
    answer: lemon squeezer
- say: and this
  view: ../../../../../../shared/data/coil100/obj034/240.png
  expect:
    answer: yoyo
