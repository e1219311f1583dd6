# Round 11's dev batch of chatter (session 25, branch parser), written before any change of
# this session: the classes still taught after session 24 (idioms WordNet lacks, a device's
# sound, a person's nickname) with sentences of their own, and new classes a newcomer says with
# an object in hand: a verdict ("easy peasy"), what it is for ("this pot is for the screws"),
# who gave it, words to a child or a pet, reading the time. None may teach, correct or verify.
# Not trained on (train.MEASURED_SETS has "round11").
#
# First run, on the unchanged code (0805428, grammar + trained parser): 11/40 taught (and 4
# more asked back "Is it really called ...?").
chatter:
  dev:
    # idioms WordNet lacks
    - "that's a real eye opener"
    - "it's the bee's knees"
    - "easy peasy"
    - "it's easy peasy lemon squeezy"
    - "this is a game changer"
    - "that was a real nail biter"
    - "it's a total no-brainer"
    - "that's the cat's pyjamas"
    - "it's a win win"
    - "it's a bit of a head scratcher"
    - "what a palaver"
    - "that's a turn up for the books"
    # a device heard, not shown
    - "that's the oven timer"
    - "oh that's the smoke alarm"
    - "there's the microwave beeping"
    - "that's just the washing machine"
    - "that'll be the kettle boiling"
    # people and pets by nickname
    - "that's my bestie lou"
    - "my bestie is coming over"
    - "that's my hubby calling"
    - "that's our neighbour's dog barking"
    - "it's my mum on the phone"
    # what a thing is for, where it came from
    - "this pot is for the screws"
    - "the kids love it on toast"
    - "haha look at this, it's a joke present from my brother"
    - "it was a gift from my aunt"
    - "I got it at the market last week"
    - "we use it every morning"
    # words to a child or a pet
    - "no, put that down, sweetie"
    - "good boy, that's a good boy"
    - "careful, that's hot"
    - "stop it, that's mine"
    # verdicts and time
    - "it's a bit much"
    - "that's the best part"
    - "it's a quarter to five"
    - "that's the last one"
    - "it's my turn now"
    - "that's a wrap"
    - "hes a bit ugly isnt he"
    - "it's a nightmare to clean"
