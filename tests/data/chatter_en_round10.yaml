# Round 10 of the chatter lines, written blind before any change (session 6, 2026-12-18) by
# the round-10 held-out helper, who had not read the grammar, the parser code,
# docs/dialogue.md or any older set's lines (only the first 20 lines of
# chatter_en_round8.yaml, for the format). What people say near the robot, often while
# holding something up, not to teach it: idioms (many with object words), people and pets,
# time and weather, TV and the phone, words to someone else in the room, thinking aloud,
# comments about an object that do not name it ("this is heavy", "it's broken again"), and
# "this is" / "it's" sentences that name no object. None may teach, correct or verify
# anything. All lines are held out: never tune on them.
#
# First run, before any change (code: branch round10 at 0805428, unchanged; this set as
# committed blind in 81bec44), a line taught if teachbot.dialogue.understanding.parse() gives
# teach, correct or verify:
#   heldout  10/88 taught
# (the 10 lines are in /work/round10/first_run_failures.txt, for the lead).
chatter:
  heldout:
    # idioms, many with object words
    - "that's the last straw"
    - "it's a piece of cake"
    - "this is a storm in a teacup"
    - "well that's a can of worms"
    - "it's not rocket science"
    - "that's the icing on the cake"
    - "this is a double edged sword"
    - "it's water under the bridge"
    - "that's a tough nut to crack"
    - "don't cry over spilt milk"
    - "this is the elephant in the room"
    - "it's a drop in the bucket"
    - "that's the pot calling the kettle black"
    - "it's six of one and half a dozen of the other"
    - "that's a red herring"
    - "it's the bee's knees"
    - "this is a wild goose chase"
    - "it's a hot potato"
    - "that's just the tip of the iceberg"
    - "he's a couch potato"
    - "she's the apple of my eye"
    - "it's a needle in a haystack"
    - "that's a whole new ball game"
    - "we're all in the same boat"
    # people and pets
    - "this is my neighbour's fault"
    - "that's my brother for you"
    - "she's a doctor now"
    - "it's my husband's birthday on sunday"
    - "the cat is sleeping on the sofa again"
    - "that's our dog barking"
    - "he's such a good boy"
    - "my daughter is coming over later"
    - "this is grandpa's favourite time of day"
    - "that's the postman"
    # time and weather
    - "it's half past four"
    - "it's freezing outside"
    - "this is the coldest december in years"
    - "it's going to snow tonight"
    - "it's getting dark already"
    - "it's nearly christmas"
    - "this is taking forever"
    - "it's monday again"
    # TV and the phone
    - "oh this is my favourite show"
    - "turn the telly up a bit"
    - "hello? yes this is maria speaking"
    - "hi mum, can i call you back"
    - "sorry i have to take this call"
    - "it's the news at six"
    - "that's the guy from the cooking programme"
    # words to someone else in the room
    - "can you pass me the salt please"
    - "darling where are my glasses"
    - "kids, dinner is ready"
    - "shut the door would you"
    - "have you seen my keys anywhere"
    - "put the kettle on love"
    - "tom, this is sarah from work"
    # thinking aloud
    - "hmm where did i leave it"
    - "now what was i doing"
    - "i wonder if it still works"
    - "let me see, where's the other one"
    - "i think i need a bigger box"
    - "ugh i forgot to buy milk"
    - "is it me or is it hot in here"
    - "what time did they say"
    # comments about an object that do not name it
    - "this is heavy"
    - "it's broken again"
    - "this is really old"
    - "it's a bit sticky"
    - "this is so pretty"
    - "it's too small for me"
    - "this is dirty, i should wash it"
    - "it's brand new"
    - "this is the wrong colour"
    - "it's still warm"
    - "that's a bit wobbly"
    - "it's upside down"
    # "this is" / "it's" sentences that name no object
    - "this is ridiculous"
    - "it's fine, don't worry"
    - "this is exactly what i needed"
    - "it's up to you"
    - "this is it"
    - "it's my turn"
    - "this is going well"
    - "that's a shame"
    - "it's a deal"
    - "this is the best day ever"
    - "it's a long story"
    - "that's a good question"
