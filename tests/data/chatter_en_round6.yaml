# Round 6 of the chatter lines (issue 23, session 22), written before any change of this session:
# what people say near a robot while holding things, not to teach it: about people, time and
# the weather, idioms ("it's a long story", "that's a piece of cake"), compliments, words to
# someone else in the room, and "this is" / "it's" sentences that are no teaching ("this is
# taking forever", "it's my turn", "this is fun"). None may teach, correct or verify anything.
# `heldout` only: never looked at for tuning (development used `chatter_en_round6_dev.yaml` and
# the older sets), never trained on (dialogue/train.py skips it).
#
# First run, before any change of session 22 (commit 1b1ee6f, grammar + trained parser):
#   3/47 taught
chatter:
  heldout:
    - "this is taking forever"
    - "it's my turn"
    - "this is fun"
    - "well it's a long story really"
    - "that's a piece of cake"
    - "it's freezing outside"
    - "it's almost lunchtime"
    - "that's my son, he's a bit shy"
    - "this is my colleague Sarah"
    - "that's the postman at the door"
    - "it's quarter to five"
    - "it's sunny today"
    - "it's been a long day"
    - "that's very kind of you"
    - "you're so clever"
    - "you are a good robot"
    - "this is amazing"
    - "it's your lucky day"
    - "that's a good idea"
    - "it's not rocket science"
    - "that's the way the cookie crumbles"
    - "this is the last one I promise"
    - "hey mike can you pass me that"
    - "honey where did you put the car keys"
    - "that's my wife calling me"
    - "it's just me"
    - "this is so exciting"
    - "that's life"
    - "it's up to you"
    - "this is my first time doing this"
    - "it's a deal"
    - "that's a shame"
    - "it's getting dark"
    - "that's my dad over there"
    - "it's monday again"
    - "this is boring"
    - "that's a lot of questions"
    - "it's a bit noisy in here"
    - "it's on the tip of my tongue"
    - "this is a good time to stop"
    - "it's my pleasure"
    - "it's easy peasy"
    - "this is a bit awkward"
    - "sam come and look at this"
    - "that's the best part"
    - "it's half seven already"
    - "this is a game changer"
