# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   PASS
name: a sandwich and a pear, a tag question on a new side, then what do you know
requires:
- ../../../../../../shared/data/coil100
objects:
  sandwich:
  - ../../../../../../shared/data/coil100/obj053/
  pear:
  - ../../../../../../shared/data/coil100/obj083/
turns:
- say: this is a sandwich
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj053/000.png
  - ../../../../../../shared/data/coil100/obj053/120.png
  expect:
    learned:
    - sandwich
- say: this is a pear
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj083/000.png
  - ../../../../../../shared/data/coil100/obj083/120.png
  expect:
    learned:
    - pear
- say: that's a sandwich, isn't it?
  view: ../../../../../../shared/data/coil100/obj053/240.png
  expect:
    answer: sandwich
    knows:
    - sandwich
    - pear
- say: so what do you know
  expect:
    reply: sandwich.*pear|pear.*sandwich
