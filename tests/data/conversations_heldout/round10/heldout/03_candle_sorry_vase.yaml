# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   FAIL (turn 2: expected the memory to know 'vase' (knows ['candle']); turn 2: expected the
#   memory not to know 'candle'; turn 4: expected answer 'vase', got 'candle')
name: a vase taught as a candle, corrected in the next breath; a teacup; both asked
requires:
- ../../../../../../shared/data/coil100
objects:
  candle:
  - ../../../../../../shared/data/coil100/obj030/
  vase:
  - ../../../../../../shared/data/coil100/obj030/
  teacup:
  - ../../../../../../shared/data/coil100/obj089/
turns:
- say: this is a candle
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj030/000.png
  - ../../../../../../shared/data/coil100/obj030/120.png
  expect:
    learned:
    - candle
- say: sorry no, it's a vase
  expect:
    knows:
    - vase
    not_knows:
    - candle
- say: and here's a teacup
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj089/000.png
  - ../../../../../../shared/data/coil100/obj089/120.png
  expect:
    learned:
    - teacup
- say: what's this one
  view: ../../../../../../shared/data/coil100/obj030/240.png
  expect:
    answer: vase
- say: this?
  view: ../../../../../../shared/data/coil100/obj089/240.png
  expect:
    answer: teacup
