# Round 10 spoken phrases for the voice test, written blind before any change (session 6,
# 2026-12-18) by the round-10 held-out helper, who had not read dialogue/, perception/speech/,
# docs/dialogue.md, docs/speech.md or any phrase bank. Short things people say aloud while
# showing an object (none longer than 12 words), mostly teaches whose object name has a
# sound-alike neighbour a recogniser can land on (the neighbour is in the comment after each
# line), with fillers and contractions as people talk, plus a few queries, verifies and
# corrections. Labels follow docs/interfaces.md: the name as said, without article or
# possessive. Held out: never tune on these. Not run here (the speech helper runs it); only
# checked that it loads: 97 phrases (88 teaches, 3 queries, 3 verifies, 3 corrections),
# 88 distinct names, none over 8 words. First run: none here (the speech helper's).
phrases:
  - {text: "this is a comb", intent: teach, label: "comb"}                # cone, come
  - {text: "that's my coat", intent: teach, label: "coat"}                # goat, code
  - {text: "here's a hat", intent: teach, label: "hat"}                   # cat, hut
  - {text: "this is the rake", intent: teach, label: "rake"}              # cake, lake
  - {text: "um this is a lamp", intent: teach, label: "lamp"}             # lamb, stamp
  - {text: "this one's a map", intent: teach, label: "map"}               # mop, nap
  - {text: "this is a mop", intent: teach, label: "mop"}                  # map, mob
  - {text: "this is a nail", intent: teach, label: "nail"}                # mail, snail
  - {text: "that's a pin", intent: teach, label: "pin"}                   # bin, pen
  - {text: "this is the bin", intent: teach, label: "bin"}                # pin, bean
  - {text: "this is a peg", intent: teach, label: "peg"}                  # pig, beg
  - {text: "this is a tap", intent: teach, label: "tap"}                  # tape, cap
  - {text: "this is some tape", intent: teach, label: "tape"}             # tap, cape
  - {text: "this is a lock", intent: teach, label: "lock"}                # log, lack
  - {text: "here's a rope", intent: teach, label: "rope"}                 # robe, soap
  - {text: "this is my robe", intent: teach, label: "robe"}               # rope, road
  - {text: "this is a kettle", intent: teach, label: "kettle"}            # cattle, metal
  - {text: "this is a whistle", intent: teach, label: "whistle"}          # thistle, missile
  - {text: "that's a candle", intent: teach, label: "candle"}             # handle, sandal
  - {text: "this is a handle", intent: teach, label: "handle"}            # candle, panel
  - {text: "this is a jar", intent: teach, label: "jar"}                  # car, jaw
  - {text: "this is my drum", intent: teach, label: "drum"}               # gum, drawn
  - {text: "this is a tie", intent: teach, label: "tie"}                  # toy, pie
  - {text: "this is a shell", intent: teach, label: "shell"}              # bell, shelf
  - {text: "here's a bell", intent: teach, label: "bell"}                 # ball, belt
  - {text: "that's a belt", intent: teach, label: "belt"}                 # bell, bolt
  - {text: "this is my pipe", intent: teach, label: "pipe"}               # pie, type
  - {text: "this is a plate", intent: teach, label: "plate"}              # plane, plait
  - {text: "this is a glove", intent: teach, label: "glove"}              # love, globe
  - {text: "this is a globe", intent: teach, label: "globe"}              # glove, robe
  - {text: "those are my boots", intent: teach, label: "boots"}           # boats, suits
  - {text: "this is a box", intent: teach, label: "box"}                  # fox, socks
  - {text: "this is a brush", intent: teach, label: "brush"}              # bush, rush
  - {text: "this is the clock", intent: teach, label: "clock"}            # cloak, lock
  - {text: "this is a ring", intent: teach, label: "ring"}                # wing, rink
  - {text: "this is a saw", intent: teach, label: "saw"}                  # sore, straw
  - {text: "this is a straw", intent: teach, label: "straw"}              # saw, draw
  - {text: "this is a file", intent: teach, label: "file"}                # pile, fail
  - {text: "these are dice", intent: teach, label: "dice"}                # mice, ice
  - {text: "this is a fan", intent: teach, label: "fan"}                  # van, pan
  - {text: "this is my van", intent: teach, label: "van"}                 # fan, ban
  - {text: "this is a pot", intent: teach, label: "pot"}                  # pod, port
  - {text: "this is a bucket", intent: teach, label: "bucket"}            # pocket, bracket
  - {text: "that's a sheet", intent: teach, label: "sheet"}               # seat, sheep
  - {text: "this is a badge", intent: teach, label: "badge"}              # batch, badger
  - {text: "this is a bib", intent: teach, label: "bib"}                  # bead, bid
  - {text: "this is a bead", intent: teach, label: "bead"}                # bread, bed
  - {text: "this is some bread", intent: teach, label: "bread"}           # bead, bred
  - {text: "this is a ladle", intent: teach, label: "ladle"}              # label, cradle
  - {text: "this is a tin", intent: teach, label: "tin"}                  # ten, tan
  - {text: "this is some soap", intent: teach, label: "soap"}             # soup, soak
  - {text: "this is a towel", intent: teach, label: "towel"}              # tower, trowel
  - {text: "this is a trowel", intent: teach, label: "trowel"}            # towel, travel
  - {text: "this is a stool", intent: teach, label: "stool"}              # tool, spool
  - {text: "this here is a spool of thread", intent: teach, label: "spool of thread"}  # stool, school
  - {text: "this is a wand", intent: teach, label: "wand"}                # wound, want
  - {text: "this is a hose", intent: teach, label: "hose"}                # house, nose
  - {text: "this is a rug", intent: teach, label: "rug"}                  # mug, rag
  - {text: "look, it's a rock", intent: teach, label: "rock"}            # sock, rack
  - {text: "ooh this is my kite", intent: teach, label: "kite"}           # kit, light
  - {text: "this is a tray", intent: teach, label: "tray"}                # train, pray
  - {text: "this is a stamp", intent: teach, label: "stamp"}              # stump, lamp
  - {text: "these are tweezers", intent: teach, label: "tweezers"}        # squeezers, tweeters
  - {text: "this is a shovel", intent: teach, label: "shovel"}            # shuffle, oval
  - {text: "that's a brick, a red one", intent: teach, label: "brick"}    # trick, break
  - {text: "right so this is a net", intent: teach, label: "net"}        # nut, neck
  - {text: "this is a lid", intent: teach, label: "lid"}                  # kid, led
  - {text: "this is a cork", intent: teach, label: "cork"}                # fork, cook
  - {text: "this is a spring", intent: teach, label: "spring"}            # string, sprint
  - {text: "this is a string", intent: teach, label: "string"}            # spring, strong
  - {text: "this is a chain", intent: teach, label: "chain"}              # cane, chin
  - {text: "this is a cane", intent: teach, label: "cane"}                # can, chain
  - {text: "this is a can", intent: teach, label: "can"}                  # cane, pan
  - {text: "here is a bat", intent: teach, label: "bat"}                  # bag, bad
  - {text: "this is my bag", intent: teach, label: "bag"}                 # bat, back
  - {text: "this is a jug", intent: teach, label: "jug"}                  # judge, bug
  - {text: "this is the mat", intent: teach, label: "mat"}                # map, mad
  - {text: "okay this is a vest", intent: teach, label: "vest"}           # best, west
  - {text: "so this is a pillow", intent: teach, label: "pillow"}         # willow, billow
  - {text: "and this one is a button", intent: teach, label: "button"}    # mutton, bottom
  - {text: "uh this is a thimble", intent: teach, label: "thimble"}       # symbol, thimbles
  - {text: "this is a peeler", intent: teach, label: "peeler"}            # pillar, dealer
  - {text: "this is my wallet", intent: teach, label: "wallet"}           # mallet, violet
  - {text: "this is a mallet", intent: teach, label: "mallet"}            # wallet, ballot
  - {text: "this is a tea bag", intent: teach, label: "tea bag"}          # t-bag, teapot
  - {text: "this is a paint brush", intent: teach, label: "paint brush"}  # pain brush
  - {text: "it's a hair clip, the pink one", intent: teach, label: "hair clip"}  # hair clip/air clip
  - {text: "this is a bottle, I mean a flask", intent: teach, label: "flask"}    # flask/flash
  # queries, verifies, corrections
  - {text: "what's this", intent: query, label: null}
  - {text: "do you know what this is", intent: query, label: null}
  - {text: "what do you call this one", intent: query, label: null}
  - {text: "is this a comb", intent: verify, label: "comb"}               # cone
  - {text: "is this the kettle", intent: verify, label: "kettle"}         # cattle
  - {text: "is that a lamp", intent: verify, label: "lamp"}               # lamb
  - {text: "no it's a cork", intent: correct, label: "cork"}              # fork
  - {text: "no, that's a towel", intent: correct, label: "towel"}         # tower
  - {text: "no it's a peg", intent: correct, label: "peg"}                # pig
