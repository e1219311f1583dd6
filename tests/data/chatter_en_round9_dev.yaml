# Round 9's dev batch of chatter (session 24, branch parser3): the classes still taught after
# session 23 (idioms WordNet lacks, figurative noun phrases after "the way", "the tip of", a
# person noun however unknown to WordNet before a first name, a sound in the house as an
# event), written with sentences of their own before any change, to develop on. None may
# teach, correct or verify. Not trained on (train.MEASURED_SETS has "round9").
#
# First run, on the unchanged code (9102977, grammar + trained parser): 14/48 taught.
chatter:
  dev:
    # an evaluative adjective and a noun, said of a person or a situation
    - "she's a smart cookie"
    - "he is a real gem"
    - "that's a tall order"
    - "it's a hard nut to crack"
    - "this is a real head scratcher"
    - "that's a sore point"
    - "he's a couch potato"
    - "it's a hot potato"
    - "that's a bright idea"
    - "it's a rough patch"
    - "this is a golden opportunity"
    - "it's a no brainer"
    - "that's a cheap shot"
    - "this is a big deal"
    - "that's a white lie"
    - "it's a small price to pay"
    - "this is a blessing in disguise"
    - "you're a star"
    - "it's a dog's life"
    - "what a tough cookie she is"
    - "that's one smart cookie"
    - "it's a tricky customer"
    - "that's a real eye opener"
    # a noun phrase after "the way", "the tip of", "the heart of" and the like
    - "that's the way the ball bounces"
    - "it's the icing on the cake"
    - "that's the last straw"
    - "it's the elephant in the room"
    - "this is the calm before the storm"
    - "that's the luck of the draw"
    - "that's the name of the game"
    - "this is the heart of the matter"
    - "it's just the tip of the problem"
    - "that's the way the world works"
    - "she's the apple of my eye"
    - "it's the bee's knees"
    # a person noun WordNet does not have, then a first name
    - "this is my roommate dave"
    - "that's my housemate priya"
    - "this is my stepdad greg"
    - "that's my bestie lou"
    - "this is my flatmate, kim"
    - "that's my workmate raj"
    # a sound in the house is an event, not a thing shown
    - "that's the oven timer"
    - "oh that's the smoke alarm"
    - "that's my phone ringing"
    - "that's the washing machine beeping"
    - "there goes the doorbell again"
    - "that'll be the postman"
    - "that's the kettle boiling"
