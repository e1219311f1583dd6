# A second dev batch of chatter for issue 23 (session 21), written before looking at any
# held-out failure. None may teach, correct or verify.
# First run, on the grammar plus the trained parser as they stood after the first dev half:
#   2/25 taught
chatter:
  dev:
    - "that's my cousin in the photo"
    - "it's ten past four"
    - "this is a nightmare"
    - "that's my grandson's voice"
    - "it's a beautiful morning"
    - "this is my husband, Paul"
    - "it's a bit of a mess"
    - "that's what I thought"
    - "it's not a big deal"
    - "this is my mother in law"
    - "that's a lot of questions"
    - "it's getting dark"
    - "that is my point exactly"
    - "this is my favourite song"
    - "it's a long way to go"
    - "that's the neighbours' cat outside"
    - "this is our first lesson"
    - "it's past midnight"
    - "that's my old teacher"
    - "it's a pleasure"
    - "this is the hard part"
    - "that's a funny story"
    - "it's always the same"
    - "this is the third time"
    - "it's a bit cold in the kitchen"
