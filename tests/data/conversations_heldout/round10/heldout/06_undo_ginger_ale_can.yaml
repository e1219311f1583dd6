# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   PASS
name: a coke can, a ginger ale can undone, the same can taught again as ginger ale
requires:
- ../../../../../../shared/data/coil100
objects:
  coke can:
  - ../../../../../../shared/data/coil100/obj062/
  ginger ale can:
  - ../../../../../../shared/data/coil100/obj049/
  ginger ale:
  - ../../../../../../shared/data/coil100/obj049/
turns:
- say: this is a coke can
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj062/000.png
  - ../../../../../../shared/data/coil100/obj062/120.png
  expect:
    learned:
    - coke can
- say: this is a ginger ale can
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj049/000.png
  - ../../../../../../shared/data/coil100/obj049/120.png
  expect:
    learned:
    - ginger ale can
- say: oops undo that
  expect:
    not_knows:
    - ginger ale can
    knows:
    - coke can
- say: this is ginger ale
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj049/000.png
  - ../../../../../../shared/data/coil100/obj049/120.png
  expect:
    learned:
    - ginger ale
- say: what is it
  view: ../../../../../../shared/data/coil100/obj062/240.png
  expect:
    answer: coke can
- say: and this
  view: ../../../../../../shared/data/coil100/obj049/240.png
  expect:
    answer: ginger ale
