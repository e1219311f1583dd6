# Round 11's dev batch of phrasings (session 25, branch parser), written before any change of
# this session, from classes a newcomer says that the older sets hold few of: a thing named by
# what it looks like ("this red thing is a tomato"), teaching frames of everyday English ("what
# you're looking at is a ...", "we call this a ..."), questions about a name the robot may know
# ("do you know the mug?", "what is a mug?", "where is the kettle?": intent `list` with the
# name, answered by whether it is known), alternative questions ("is this a mug or a cup?":
# a query), "a pair of" (the name policy: the pair is part of the name, as "a pair of
# scissors"), one-word things WordNet lists first as something else ("a light", "a fan"),
# repairs with "no hang on", "no, hold on", "make that". All `dev`; not trained on
# (train.MEASURED_SETS has "round11").
#
# First run, on the unchanged code (0805428, grammar + trained parser): 34/59 (0.576).
phrasings:
  # a thing named by what it looks like: the description is no name
  - {split: dev, text: "this blue thing is a wall hook", intent: teach, label: wall hook}
  - {split: dev, text: "this red thing is a tomato", intent: teach, label: tomato}
  - {split: dev, text: "the green one is a lime", intent: teach, label: lime}
  - {split: dev, text: "this round thing is called a ball", intent: teach, label: ball}
  - {split: dev, text: "this shiny thing here is a spoon", intent: teach, label: spoon}
  - {split: dev, text: "this little white thing is a mouse", intent: teach, label: mouse}
  - {split: dev, text: "the big black one is a speaker", intent: teach, label: speaker}
  - {split: dev, text: "this wooden thing is a spatula", intent: teach, label: spatula}
  # everyday teaching frames
  - {split: dev, text: "what you're looking at is a cheese grater", intent: teach, label: cheese grater}
  - {split: dev, text: "we call this a colander", intent: teach, label: colander}
  - {split: dev, text: "this is what's called a funnel", intent: teach, label: funnel}
  - {split: dev, text: "this little guy is a rubber duck", intent: teach, label: rubber duck}
  - {split: dev, text: "so this here is a stapler", intent: teach, label: stapler}
  - {split: dev, text: "that there's a torch", intent: teach, label: torch}
  - {split: dev, text: "the name of this is corkscrew", intent: teach, label: corkscrew}
  - {split: dev, text: "it's known as a whisk", intent: teach, label: whisk}
  - {split: dev, text: "ok so this one's a ladle", intent: teach, label: ladle}
  - {split: dev, text: "I'm holding a tape measure", intent: teach, label: tape measure}
  # one-word things WordNet lists first as something else
  - {split: dev, text: "this is a light", intent: teach, label: light}
  - {split: dev, text: "this is a fan", intent: teach, label: fan}
  - {split: dev, text: "it's a watch", intent: teach, label: watch}
  - {split: dev, text: "this is a pen", intent: teach, label: pen}
  - {split: dev, text: "this is a lamp", intent: teach, label: lamp}
  - {split: dev, text: "this is a file", intent: teach, label: file}
  # "a pair of": part of the name, as "a pair of scissors" (the one name policy)
  - {split: dev, text: "this is a pair of pliers", intent: teach, label: pair of pliers}
  - {split: dev, text: "these are a pair of gloves", intent: teach, label: pair of gloves}
  - {split: dev, text: "it's a pair of tongs", intent: teach, label: pair of tongs}
  # a name the robot may know, asked about without anything shown
  - {split: dev, text: "do you know the mug?", intent: list, label: mug}
  - {split: dev, text: "what is a mug?", intent: list, label: mug}
  - {split: dev, text: "where is the mug?", intent: list, label: mug}
  - {split: dev, text: "do you know what a kettle is?", intent: list, label: kettle}
  - {split: dev, text: "have you seen my keys?", intent: list, label: keys}
  - {split: dev, text: "do you remember the teapot?", intent: list, label: teapot}
  - {split: dev, text: "have I shown you the stapler?", intent: list, label: stapler}
  - {split: dev, text: "is the lamp one of the things you know?", intent: list, label: lamp}
  - {split: dev, text: "where's my phone", intent: list, label: phone}
  # alternative questions: which of two (a query)
  - {split: dev, text: "is this a mug or a cup?", intent: query, label: null}
  - {split: dev, text: "is it a spoon or a fork", intent: query, label: null}
  - {split: dev, text: "would you say this is a bowl or a plate?", intent: query, label: null}
  - {split: dev, text: "is this the yoyo or the alien", intent: query, label: null}
  # other queries of everyday English
  - {split: dev, text: "what would you call this?", intent: query, label: null}
  - {split: dev, text: "name this", intent: query, label: null}
  - {split: dev, text: "what am I holding up?", intent: query, label: null}
  - {split: dev, text: "tell me what this is", intent: query, label: null}
  - {split: dev, text: "who's this", intent: query, label: null}
  # repairs
  - {split: dev, text: "this is a spoon no hang on it's a fork", intent: teach, label: fork}
  - {split: dev, text: "it's a cup, no, hold on, a mug", intent: teach, label: mug}
  - {split: dev, text: "this is a plate, make that a saucer", intent: teach, label: saucer}
  # words to someone else after a correction-shaped start: talk
  - {split: dev, text: "no, that's the bus, honey, we have to go", intent: other, label: null}
  - {split: dev, text: "no, that's the door, sweetie, go and get it", intent: other, label: null}
  # forgetting and renaming in other words
  - {split: dev, text: "bin the swim ring", intent: forget, label: swim ring}
  - {split: dev, text: "get rid of the teapot", intent: forget, label: teapot}
  - {split: dev, text: "delete everything about the lamp", intent: forget, label: lamp}
  # confirmations and denials
  - {split: dev, text: "yep that's the one", intent: confirm, label: null}
  - {split: dev, text: "spot on, well done", intent: confirm, label: null}
  - {split: dev, text: "nope, not even close", intent: deny, label: null}
  # names with a proper name and possessives
  - {split: dev, text: "this is my grandma's teapot", intent: teach, label: teapot}
  - {split: dev, text: "this is Bert, my cactus", intent: teach, label: bert}
  - {split: dev, text: "the kids named it Sparky", intent: teach, label: sparky}
