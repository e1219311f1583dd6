# Round 10 held-out conversation, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, docs/dialogue.md
# or any older conversation but one (for the format). Expectations follow README.md and
# docs/interfaces.md only. Not changed after the first run.
# First run, before any change (code: branch round10 at 0805428, unchanged; file as
# committed blind in 48e2f54; 9/14 of round 10 passed):
#   FAIL (turn 1: expected to learn ['new york mug'], learned []; turn 3: expected answer 'new
#   york mug', got 'cat food tin')
name: 'an elderly person: a mug with an afterthought about the grandson, a cat food tin'
requires:
- ../../../../../../shared/data/coil100
objects:
  new york mug:
  - ../../../../../../shared/data/coil100/obj045/
  cat food tin:
  - ../../../../../../shared/data/coil100/obj029/
turns:
- say: now this is my new york mug, my grandson brought it back from his trip
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj045/000.png
  - ../../../../../../shared/data/coil100/obj045/120.png
  expect:
    learned:
    - new york mug
    not_knows:
    - trip
    - grandson
- say: and this is the cat food tin
  interaction: show
  views:
  - ../../../../../../shared/data/coil100/obj029/000.png
  - ../../../../../../shared/data/coil100/obj029/120.png
  expect:
    learned:
    - cat food tin
- say: what's this one, dear
  view: ../../../../../../shared/data/coil100/obj045/240.png
  expect:
    answer: new york mug
- say: and this
  view: ../../../../../../shared/data/coil100/obj029/240.png
  expect:
    answer: cat food tin
