# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   FAIL (turn 4: expected answer 'freddie', got None)
name: a frog and a rubber duck; the frog renamed by its pet name; asked who's this
requires:
- ../../../../../../shared/data/coil100
objects:
  frog:
  - ../../../../../../shared/data/coil100/obj028/
  freddie:
  - ../../../../../../shared/data/coil100/obj028/
  rubber duck:
  - ../../../../../../shared/data/coil100/obj074/
turns:
- say: this is my frog
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj028/000.png
  - ../../../../../../shared/data/coil100/obj028/120.png
  expect:
    learned:
    - frog
- say: and that's the rubber duck
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj074/000.png
  - ../../../../../../shared/data/coil100/obj074/120.png
  expect:
    learned:
    - rubber duck
- say: actually the frog is called freddie
  expect:
    knows:
    - freddie
    - rubber duck
    not_knows:
    - frog
- say: who's this then
  view: ../../../../../../shared/data/coil100/obj028/240.png
  expect:
    answer: freddie
- say: and this
  view: ../../../../../../shared/data/coil100/obj074/240.png
  expect:
    answer: rubber duck
