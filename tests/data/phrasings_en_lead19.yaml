# A new user's phrasings, batch F, written by the lead in session 19 before any change for
# them (not looking at the grammar). First run: 39/44. Then fixed: "a thing called a whisk",
# "guess what this is" (the opener "guess what" is kept before a bare "this is"), "no silly,
# it's a carrot" (a vocative after "no"), "forget what the hair dryer is". Left then: "this is
# one of my socks" taught "socks"; since session 20 (partitives) it teaches "sock". Now a
# regression guard.
phrasings:
  - {text: "robot look, a teapot", intent: teach, label: teapot}
  - {text: "see this? it's a measuring cup", intent: teach, label: measuring cup}
  - {text: "this would be my reading glasses", intent: teach, label: reading glasses}
  - {text: "meet my rubber duck", intent: teach, label: rubber duck}
  - {text: "this is called an egg timer", intent: teach, label: egg timer}
  - {text: "we call it a hair dryer", intent: teach, label: hair dryer}
  - {text: "learn this one please: a bottle opener", intent: teach, label: bottle opener}
  - {text: "ok here's a thing called a whisk", intent: teach, label: whisk}
  - {text: "this is a stapler, remember it", intent: teach, label: stapler}
  - {text: "so um this is an ice cream scoop", intent: teach, label: ice cream scoop}
  - {text: "it's a hand mirror", intent: teach, label: hand mirror}
  - {text: "this is one of my socks", intent: teach, label: sock}
  - {text: "Look at this. It's a paper clip.", intent: teach, label: paper clip}
  - {text: "and this is the cheese grater", intent: teach, label: cheese grater}
  - {text: "what have I got here?", intent: query, label: null}
  - {text: "what's that?", intent: query, label: null}
  - {text: "any idea what this is?", intent: query, label: null}
  - {text: "guess what this is", intent: query, label: null}
  - {text: "what am I holding", intent: query, label: null}
  - {text: "name this object", intent: query, label: null}
  - {text: "is that my hair brush?", intent: verify, label: hair brush}
  - {text: "do you think it's a sponge?", intent: verify, label: sponge}
  - {text: "is this one the red marker?", intent: verify, label: red marker}
  - {text: "no silly, it's a carrot", intent: correct, label: carrot}
  - {text: "no, wrong, that's a lemon", intent: correct, label: lemon}
  - {text: "uh no, it's actually my wallet", intent: correct, label: wallet}
  - {text: "not a mug, a jar", intent: correct, label: jar}
  - {text: "no you got it wrong, it's a tea towel", intent: correct, label: tea towel}
  - {text: "that's right", intent: confirm, label: null}
  - {text: "yes it is", intent: confirm, label: null}
  - {text: "you got it", intent: confirm, label: null}
  - {text: "spot on", intent: confirm, label: null}
  - {text: "nope, wrong", intent: deny, label: null}
  - {text: "no it isn't", intent: deny, label: null}
  - {text: "that's not it", intent: deny, label: null}
  - {text: "please delete the teapot", intent: forget, label: teapot}
  - {text: "forget what the hair dryer is", intent: forget, label: hair dryer}
  - {text: "unlearn the whisk", intent: forget, label: whisk}
  - {text: "what do you know so far?", intent: list, label: null}
  - {text: "what have you learned?", intent: list, label: null}
  - {text: "show me everything you remember", intent: list, label: null}
  - {text: "Okay, so, this is, um, a can opener.", intent: teach, label: can opener}
  - {text: "What's this thing?", intent: query, label: null}
  - {text: "No. That's a spoon.", intent: correct, label: spoon}
