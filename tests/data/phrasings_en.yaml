# Held-out phrasings for teachbot's parser: written without looking at the grammar.
#
# Contract: intent in {teach, query, verify, correct, confirm, deny, forget, list, other}.
# label = object name as said, leading articles/possessives and fillers dropped,
# lowercased, no punctuation, plural kept; null for query/confirm/deny/list/other.
phrasings:
  # ---------------------------------------------------------------- teach
  - {text: "this is an apple", intent: teach, label: apple}
  - {text: "This is an Apple!", intent: teach, label: apple}
  - {text: "THIS IS A CUP", intent: teach, label: cup}
  - {text: "this... is a cup", intent: teach, label: cup}
  - {text: "this is a grape", intent: teach, label: grape}
  - {text: "this is a hard drive", intent: teach, label: hard drive}
  - {text: "this is an umbrella", intent: teach, label: umbrella}
  - {text: "this is my red mug", intent: teach, label: red mug}
  - {text: "this is the remote control", intent: teach, label: remote control}
  - {text: "This Is My Coffee Mug", intent: teach, label: coffee mug}
  - {text: "this is a pair of scissors", intent: teach, label: pair of scissors}
  - {text: "this is my phone charger", intent: teach, label: phone charger}
  - {text: "this is your charger", intent: teach, label: charger}
  - {text: "this is his hat", intent: teach, label: hat}
  - {text: "this is her bag", intent: teach, label: bag}
  - {text: "this is our kettle", intent: teach, label: kettle}
  - {text: "this is an um pencil", intent: teach, label: pencil}
  - {text: "this is a, uh, stapler", intent: teach, label: stapler}
  - {text: "this is my, um, water bottle", intent: teach, label: water bottle}
  - {text: "er this is a uh tennis ball", intent: teach, label: tennis ball}
  - {text: "um, this is a spoon", intent: teach, label: spoon}
  - {text: "hmm, this is a bowl", intent: teach, label: bowl}
  - {text: "ok so this is a coffee mug", intent: teach, label: coffee mug}
  - {text: "look, this is a tennis ball", intent: teach, label: tennis ball}
  - {text: "alright, this is a toy car", intent: teach, label: toy car}
  - {text: "so this is a lemon", intent: teach, label: lemon}
  - {text: "hey robot, this is a book", intent: teach, label: book}
  - {text: "now, this is a pen", intent: teach, label: pen}
  - {text: "please remember that this is my wallet", intent: teach, label: wallet}
  - {text: "remember this is a stapler", intent: teach, label: stapler}
  - {text: "remember that this is a toothbrush", intent: teach, label: toothbrush}
  - {text: "this one is called a marker", intent: teach, label: marker}
  - {text: "this is called a spatula", intent: teach, label: spatula}
  - {text: "this thing here is a flashlight", intent: teach, label: flashlight}
  - {text: "I'm holding a banana", intent: teach, label: banana}
  - {text: "I'm holding my keys", intent: teach, label: keys}
  - {text: "i'm holding a pair of scissors", intent: teach, label: pair of scissors}
  - {text: "here is my phone", intent: teach, label: phone}
  - {text: "here's my laptop", intent: teach, label: laptop}
  - {text: "this is what we call a whisk", intent: teach, label: whisk}
  - {text: "meet my teddy bear", intent: teach, label: teddy bear}
  - {text: "that over there is a lamp", intent: teach, label: lamp}
  - {text: "that thing over there is a plant", intent: teach, label: plant}
  - {text: "that is a chair", intent: teach, label: chair}
  - {text: "that's a clock", intent: teach, label: clock}
  - {text: "it's a notebook", intent: teach, label: notebook}
  - {text: "these are my keys", intent: teach, label: keys}
  - {text: "these are my glasses", intent: teach, label: glasses}
  - {text: "those are scissors", intent: teach, label: scissors}
  - {text: "these are called chopsticks", intent: teach, label: chopsticks}

  # ---------------------------------------------------------------- query
  - {text: "what is this", intent: query, label: null}
  - {text: "What is this??", intent: query, label: null}
  - {text: "WHAT IS THIS", intent: query, label: null}
  - {text: "what's this?", intent: query, label: null}
  - {text: "what's that", intent: query, label: null}
  - {text: "what is that?", intent: query, label: null}
  - {text: "what is it?", intent: query, label: null}
  - {text: "what is this thing?", intent: query, label: null}
  - {text: "what object is this", intent: query, label: null}
  - {text: "do you know what this is?", intent: query, label: null}
  - {text: "can you tell me what this is", intent: query, label: null}
  - {text: "do you remember what this is?", intent: query, label: null}
  - {text: "what do you think this is?", intent: query, label: null}
  - {text: "what am I holding?", intent: query, label: null}
  - {text: "and this one?", intent: query, label: null}
  - {text: "what do you call this?", intent: query, label: null}
  - {text: "what's this called?", intent: query, label: null}
  - {text: "what's the name of this?", intent: query, label: null}
  - {text: "name this object", intent: query, label: null}
  - {text: "can you name this?", intent: query, label: null}
  - {text: "what are these?", intent: query, label: null}
  - {text: "um, what is this?", intent: query, label: null}
  - {text: "hmm what's this one?", intent: query, label: null}
  - {text: "ok so what is this?", intent: query, label: null}
  - {text: "hey robot, what's this?", intent: query, label: null}
  - {text: "alright, what's this one?", intent: query, label: null}

  # ---------------------------------------------------------------- verify
  - {text: "is this a cup?", intent: verify, label: cup}
  - {text: "is this an apple?", intent: verify, label: apple}
  - {text: "Is this a Banana?", intent: verify, label: banana}
  - {text: "IS THIS AN ORANGE??", intent: verify, label: orange}
  - {text: "is that my phone?", intent: verify, label: phone}
  - {text: "is this the stapler?", intent: verify, label: stapler}
  - {text: "is it a pen?", intent: verify, label: pen}
  - {text: "is that a remote control?", intent: verify, label: remote control}
  - {text: "is this my water bottle?", intent: verify, label: water bottle}
  - {text: "is this a tennis ball?", intent: verify, label: tennis ball}
  - {text: "is that a pair of scissors?", intent: verify, label: pair of scissors}
  - {text: "is this your charger?", intent: verify, label: charger}
  - {text: "are these my keys?", intent: verify, label: keys}
  - {text: "are those scissors?", intent: verify, label: scissors}
  - {text: "is this one a fork?", intent: verify, label: fork}
  - {text: "do you think this is a mug?", intent: verify, label: mug}
  - {text: "do you think that's a lemon?", intent: verify, label: lemon}
  - {text: "would you say this is a plate?", intent: verify, label: plate}
  - {text: "um, is this a spoon?", intent: verify, label: spoon}
  - {text: "is this a, uh, notebook?", intent: verify, label: notebook}
  - {text: "so is this a toy car?", intent: verify, label: toy car}
  - {text: "hey robot, is this a book?", intent: verify, label: book}

  # ---------------------------------------------------------------- correct
  - {text: "no, it's a pear", intent: correct, label: pear}
  - {text: "no that's a pear", intent: correct, label: pear}
  - {text: "wrong, it's a pear", intent: correct, label: pear}
  - {text: "not an apple, a pear", intent: correct, label: pear}
  - {text: "actually, it's a pear", intent: correct, label: pear}
  - {text: "no no, this is a banana", intent: correct, label: banana}
  - {text: "it's not a cup, it's a glass", intent: correct, label: glass}
  - {text: "that's not a mug, it's a cup", intent: correct, label: cup}
  - {text: "No! It's a Spoon.", intent: correct, label: spoon}
  - {text: "nope, it's a fork", intent: correct, label: fork}
  - {text: "no, this is my phone", intent: correct, label: phone}
  - {text: "no, it's actually a water bottle", intent: correct, label: water bottle}
  - {text: "no, that's my coffee mug", intent: correct, label: coffee mug}
  - {text: "no, these are my glasses", intent: correct, label: glasses}
  - {text: "no, it's her bag", intent: correct, label: bag}
  - {text: "uh no, it's a marker", intent: correct, label: marker}
  - {text: "wrong, that's a remote control", intent: correct, label: remote control}
  - {text: "wrong! this one is called a stapler", intent: correct, label: stapler}
  - {text: "incorrect, it's a pencil", intent: correct, label: pencil}
  - {text: "that's wrong, it's a plate", intent: correct, label: plate}
  - {text: "not quite, it's a lemon", intent: correct, label: lemon}
  - {text: "actually this is a tennis ball", intent: correct, label: tennis ball}

  # ---------------------------------------------------------------- confirm
  - {text: "yes", intent: confirm, label: null}
  - {text: "Yes!", intent: confirm, label: null}
  - {text: "yeah", intent: confirm, label: null}
  - {text: "yep", intent: confirm, label: null}
  - {text: "sure", intent: confirm, label: null}
  - {text: "right", intent: confirm, label: null}
  - {text: "correct", intent: confirm, label: null}
  - {text: "exactly", intent: confirm, label: null}
  - {text: "absolutely", intent: confirm, label: null}
  - {text: "that's right", intent: confirm, label: null}
  - {text: "that's correct", intent: confirm, label: null}
  - {text: "you got it", intent: confirm, label: null}
  - {text: "you're right", intent: confirm, label: null}
  - {text: "yes it is", intent: confirm, label: null}
  - {text: "yes, that's right", intent: confirm, label: null}
  - {text: "uh, yes", intent: confirm, label: null}

  # ---------------------------------------------------------------- deny
  - {text: "no", intent: deny, label: null}
  - {text: "nope", intent: deny, label: null}
  - {text: "nah", intent: deny, label: null}
  - {text: "wrong", intent: deny, label: null}
  - {text: "incorrect", intent: deny, label: null}
  - {text: "that's wrong", intent: deny, label: null}
  - {text: "no, that's wrong", intent: deny, label: null}
  - {text: "that's not right", intent: deny, label: null}
  - {text: "that's not it", intent: deny, label: null}
  - {text: "you're wrong", intent: deny, label: null}
  - {text: "no it isn't", intent: deny, label: null}
  - {text: "no it's not", intent: deny, label: null}
  - {text: "not really", intent: deny, label: null}
  - {text: "um, no", intent: deny, label: null}

  # ---------------------------------------------------------------- forget
  - {text: "forget the apple", intent: forget, label: apple}
  - {text: "please forget my mug", intent: forget, label: mug}
  - {text: "delete the stapler", intent: forget, label: stapler}
  - {text: "forget about the keys", intent: forget, label: keys}
  - {text: "remove the banana from your memory", intent: forget, label: banana}
  - {text: "Forget the remote control.", intent: forget, label: remote control}
  - {text: "please delete the coffee mug", intent: forget, label: coffee mug}
  - {text: "erase the tennis ball", intent: forget, label: tennis ball}
  - {text: "um, forget the spoon", intent: forget, label: spoon}
  - {text: "can you forget the lemon?", intent: forget, label: lemon}
  - {text: "you can forget the toy car", intent: forget, label: toy car}
  - {text: "ok, forget about my glasses", intent: forget, label: glasses}
  - {text: "delete my phone from your memory", intent: forget, label: phone}
  - {text: "hey robot, forget the book", intent: forget, label: book}
  - {text: "forget the pair of scissors", intent: forget, label: pair of scissors}

  # ---------------------------------------------------------------- list
  - {text: "what do you know?", intent: list, label: null}
  - {text: "so, what do you know now?", intent: list, label: null}
  - {text: "what objects do you know", intent: list, label: null}
  - {text: "um, what objects do you know?", intent: list, label: null}
  - {text: "which objects do you know?", intent: list, label: null}
  - {text: "what things do you know?", intent: list, label: null}
  - {text: "list everything you know", intent: list, label: null}
  - {text: "list all the objects you know", intent: list, label: null}
  - {text: "can you list everything you've learned?", intent: list, label: null}
  - {text: "which things have you learned?", intent: list, label: null}
  - {text: "what have you learned so far", intent: list, label: null}
  - {text: "tell me what you know", intent: list, label: null}
  - {text: "show me what you know", intent: list, label: null}
  - {text: "what objects have I taught you?", intent: list, label: null}
  - {text: "what did I teach you?", intent: list, label: null}

  # ---------------------------------------------------------------- other
  # greetings, thanks, goodbyes
  - {text: "hello", intent: other, label: null}
  - {text: "hi there!", intent: other, label: null}
  - {text: "hey robot", intent: other, label: null}
  - {text: "good morning", intent: other, label: null}
  - {text: "nice to meet you", intent: other, label: null}
  - {text: "thank you", intent: other, label: null}
  - {text: "thanks!", intent: other, label: null}
  - {text: "bye", intent: other, label: null}
  - {text: "goodbye", intent: other, label: null}
  - {text: "see you later", intent: other, label: null}
  # weather and time remarks
  - {text: "the weather is nice today", intent: other, label: null}
  - {text: "it's raining", intent: other, label: null}
  - {text: "it's sunny outside", intent: other, label: null}
  - {text: "it's cold in here", intent: other, label: null}
  - {text: "it's getting dark", intent: other, label: null}
  - {text: "it's late", intent: other, label: null}
  # evaluative remarks that look like "this is / that's / it's X"
  - {text: "this is great", intent: other, label: null}
  - {text: "this is so cool", intent: other, label: null}
  - {text: "this is fun", intent: other, label: null}
  - {text: "this is hard", intent: other, label: null}
  - {text: "this is boring", intent: other, label: null}
  - {text: "this is amazing!", intent: other, label: null}
  - {text: "this is taking forever", intent: other, label: null}
  - {text: "that's interesting", intent: other, label: null}
  - {text: "that's amazing", intent: other, label: null}
  - {text: "that's funny", intent: other, label: null}
  - {text: "that's awesome", intent: other, label: null}
  - {text: "that's too bad", intent: other, label: null}
  - {text: "it is what it is", intent: other, label: null}
  # unrelated questions
  - {text: "how are you?", intent: other, label: null}
  - {text: "ok so how are you?", intent: other, label: null}
  - {text: "what time is it?", intent: other, label: null}
  - {text: "Um, what time is it?", intent: other, label: null}
  - {text: "where is the kitchen?", intent: other, label: null}
  - {text: "what's your name?", intent: other, label: null}
  - {text: "what's the weather like today?", intent: other, label: null}
  - {text: "is it going to rain today?", intent: other, label: null}
  - {text: "what is the capital of France?", intent: other, label: null}
  - {text: "who made you?", intent: other, label: null}
  # unrelated commands and statements
  - {text: "turn left", intent: other, label: null}
  - {text: "hey robot, turn right", intent: other, label: null}
  - {text: "stop", intent: other, label: null}
  - {text: "come here", intent: other, label: null}
  - {text: "tell me a joke", intent: other, label: null}
  - {text: "I'm tired", intent: other, label: null}
