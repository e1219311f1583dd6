# A new user's phrasings, batch G, written by the lead in session 20 before any change for
# them: one object out of several ("one of my socks"), with a count in between ("one of my
# three pencils"), and the plurals that must stay plural. Expected labels are what a person
# means, not what the grammar did. First run (before the change): 4/18; after the
# partitive rule (`partitives`, `counts`, the lexicon's singular): 17/18. Left: "what is
# this one of?" (an odd question, read as no intent).
phrasings:
  - {text: "that's one of the cups", intent: teach, label: cup}
  - {text: "this is one of those markers", intent: teach, label: marker}
  - {text: "it's one of the boxes", intent: teach, label: box}
  - {text: "that's one of our knives", intent: teach, label: knife}
  - {text: "this is one of many spoons", intent: teach, label: spoon}
  - {text: "this is one of my red socks", intent: teach, label: red sock}
  - {text: "this is one of my teddy bears", intent: teach, label: teddy bear}
  - {text: "here's one of my pencils", intent: teach, label: pencil}
  - {text: "that's one of my three pencils", intent: teach, label: pencil}
  - {text: "this is one of several batteries", intent: teach, label: battery}
  - {text: "this one is one of the brushes", intent: teach, label: brush}
  - {text: "this is one of my keys", intent: teach, label: key}
  - {text: "this is one more cup", intent: teach, label: cup}
  - {text: "these are my glasses", intent: teach, label: glasses}
  - {text: "this is one of the scissors", intent: teach, label: scissors}
  - {text: "this is my sock", intent: teach, label: sock}
  - {text: "it's one of them", intent: other, label: null}
  - {text: "what is this one of?", intent: query, label: null}
