# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   PASS
name: a tape dispenser, a phone call in the middle, then the glue; both asked
requires:
- ../../../../../../shared/data/coil100
objects:
  tape dispenser:
  - ../../../../../../shared/data/coil100/obj040/
  glue:
  - ../../../../../../shared/data/coil100/obj033/
turns:
- say: this is the tape dispenser
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj040/000.png
  - ../../../../../../shared/data/coil100/obj040/120.png
  - ../../../../../../shared/data/coil100/obj040/240.png
  expect:
    learned:
    - tape dispenser
- say: hello? oh hi, yes, i'm in the middle of something
  expect:
    state: idle
    not_knows:
    - something
- say: ok sorry where was i, this is the glue
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj033/000.png
  - ../../../../../../shared/data/coil100/obj033/120.png
  - ../../../../../../shared/data/coil100/obj033/240.png
  expect:
    learned:
    - glue
- say: what's this
  view: ../../../../../../shared/data/coil100/obj040/060.png
  expect:
    answer: tape dispenser
- say: and this
  view: ../../../../../../shared/data/coil100/obj033/060.png
  expect:
    answer: glue
