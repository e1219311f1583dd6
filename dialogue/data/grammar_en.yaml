# teachbot's English grammar: what people say while teaching a robot objects.
#
# The `intents`, `lists` and `expansion_rules` sections are hassil's template language
# (https://github.com/home-assistant/hassil): [optional], (alt|ernative), <rule>, {slot}.
# `{name}` and `{wrong}` are wildcards: the open-vocabulary object name.
# The `normalize` section is teachbot's own: applied to the text before matching and to the
# captured name after it (dialogue/understanding.py).
language: en

normalize:
  # Spelled-out forms, so that templates need one spelling ("what's" = "what is").
  contractions:
    "what's": what is
    "name's": name is
    "whats": what is
    "that's": that is
    "thats": that is
    "it's": it is
    "its": it is
    "this's": this is
    "here's": here is
    "there's": there is
    "i'm": i am
    "im": i am
    "you're": you are
    "they're": they are
    "we're": we are
    "isn't": is not
    "isnt": is not
    "aren't": are not
    "don't": do not
    "dont": do not
    "doesn't": does not
    "didn't": did not
    "can't": can not
    "cannot": can not
    "won't": will not
    "let's": let us
    "who's": who is
    "whos": who is
    "wheres": where is
    "where's": where is
    "how's": how is
    "you've": you have
    "i've": i have
    "what've": what have
    "those're": those are
    "these're": these are
    "one's": one is
    "guy's": guy is
    "i'd": i would
    "you'd": you would
    "we'd": we would
    "he's": he is
    "she's": she is
    # backchannels written with a hyphen
    "mm-hm": mhm
    "mm-hmm": mhm
    "mhmm": mhm
    "uh-huh": uh huh
  # Hesitations: removed wherever they occur, so they never become part of a name.
  # Backchannels that mean yes, read before the fillers (whose "uh" and "mm" they hold:
  # "uh huh" was "huh", a pardon).
  backchannels: ["uh huh", "uh-huh", "uh hu", "mm hmm", "mm-hmm", "mm hm", "mm-hm", "mhm",
                 "mhmm", "m-hm"]
  fillers: [um, umm, uh, uhh, uhm, er, erm, err, hmm, hm, mm, mmm, ah, ahh, eh]
  # A name that starts with one of these is a proper name, however it is written ("my
  # daughter calls it mr fluffy", "this is captain fluff").
  titles: [mr, mrs, miss, ms, mister, dr, captain, sir, lady, lord, professor, prof, auntie,
           aunty, princess, prince, king, queen, sergeant, duke, madame, monsieur, senor]
  # Words of character: before a noun with a person sense the name is a figure of speech said
  # of someone ("a tough cookie", "a sly fox"; names.NamePolicy._figure_of_speech). The
  # trained parser's generated chatter uses the same list (paraphrases_en.yaml {character}).
  character_words: [tough, smart, clever, sly, crafty, tricky, wise, cheeky, shrewd, wily,
                    sneaky, brave, daft, hard, cool, sharp, bright, lucky, nasty, rotten, odd,
                    funny, dark, loose, cunning, wicked, silly, lazy, nosy, grumpy]
  # Intensifiers: before a noun that is not first of all a thing, talk ("a real eye opener").
  intensifiers: [real, total, complete, absolute, utter, proper, right, "true", perfect]
  # Dropped from the front of a name: "my red mug" -> "red mug".
  determiners: [also, a, an, the, my, your, his, her, our, their, its, this, that, these, those,
                some, another, one, "one of", "one of my", "one of the", "another of",
                "another one of", "each of", "just one of", "of course", "kind of",
                "sort of", "type of", "a kind of", "a sort of", "a type of", "my friend", "my friend the",
                "my little friend", "my little friend the", "our friend", "our friend the",
                "friend the", "little friend the", "a lot of", "lot of", "lots of", "a bunch of",
                "bunch of", "plenty of", "the same", "one more", "view of", "other view of",
                "side of", "other side of", "back of", "front of", "angle of", "other angle of",
                "in english", "in my language", "two of", "three of", "some of", "a few of",
                "both of", "a couple of", "two of my", "two of the", "some of my",
                # learner English: "this is calling cup", "it is called as telephone"
                calling, called, "called as", named,
                # adverbs before the name ("this is literally a plate", "still a cup")
                literally, simply, definitely, totally, kinda, honestly, clearly, obviously,
                technically, apparently, supposedly, basically, seriously, truly, only, still,
                even, usually, always, just, probably, certainly, surely]
  # Dropped from the end of a name: "a stapler right here" -> "stapler".
  trailing: [instead, here, "right here", "over here", there, "over there", "right there", please,
             "i think", "i guess", "i believe", now, "by the way", too, also, okay, ok,
             "you know", "for you", again, then, "if you like", "remember", "remember that",
             "of mine", "of yours", "thank you", thanks, "in my hand", "in my hands", "as well",
             "once more", "one more time", "of course", really, "any more", anymore,
             lol, haha, "ha ha", hehe, btw, lmao, xd]
  # A "name" made only of these words is chatter, not an object: "this is great".
  not_names: [nice, great, good, bad, cool, awesome, amazing, fun, funny, hard, easy, late,
              early, cold, hot, warm, wet, dry, raining, snowing, sunny, cloudy, windy, weird,
              strange, interesting, boring, beautiful, lovely, ugly, wonderful, terrible,
              horrible, fine, ok, okay, right, wrong, correct, "true", "false", new, old, big,
              small, heavy, light, cute, sad, happy, tired, ready, done, broken, mine, yours,
              it, this, that, these, those, me, you, him, her, us, them, here, there, so, very,
              really, too, quite, pretty, not, just, what, who, where, when, why, how, which,
              is, are, was, were, be, am, enough, perfect, crazy, silly, annoying, exciting,
              excellent, brilliant, fantastic, terrific, incredible, impressive, difficult,
              simple, important, possible, impossible, "true", sure, "yes", "no", nothing,
              something, everything, anything, all, time, today, tomorrow, yesterday, now,
              later, soon, better, worse, best, worst, more, less, much, many, lot, "a lot",
              "going", "over", "fair", "unfair", "taking so long", "taking forever", thing, things,
              stuff, object, objects, item, items, well, huh, dunno, duh, meh, eh, hmm, pardon,
              same, whatever, idea, clue, sorry, one, two, three, four, five, six, seven, eight,
              nine, ten, eleven, twelve, noon, midnight, morning, evening, night, weekend,
              monday, tuesday, wednesday, thursday, friday, saturday, sunday, lunchtime,
              first, second, third, fourth, fifth, last, next, final, tricky, tough, hardest,
              easiest, toughest, trickiest]
  # Nor one that ends with one of these ("it's cold in here", "this is taking forever").
  not_name_ends: [instead, in, "on", at, of, to, for, with, from, by, outside, inside, today, tonight,
                  forever, already, yet, again, anymore, is, are, was, a, an, the, and, or, but,
                  it, this, that, me, you, right, correct, ever]
  # A name that starts with one of these is a clause, not an object ("it is what it is").
  not_name_starts: [what, who, where, when, why, how, which, if, because, so, very, really,
                    from, in, "on", at, with, by,
                    too, not, just, going, gonna, i, you, he, she, we, they, it, there, getting,
                    being, is, are, was, were, to, for, about, and, but, or, would, will,
                    should, could, might, must, be, been, had, does, did, am, same, sorry,
                    pardon, dunno, whatever, "yes", yeah, yep, "no", nope, nah, something,
                    anything, nothing, everything, someone, somebody]
  # A name that starts or ends with one of these is talk about time, the weather, a comparison
  # or a material ("nearly
  # ten", "half past three", "the weekend soon", "as before", "made of plastic"), never an
  # object name: the trained parser may
  # not teach those words either.
  chatter_starts: [bit, nearly, almost, about, around, half, quarter, raining, pouring, snowing,
                   as, made]
  chatter_ends: [exactly, soon, ago, than, tonight, today, tomorrow, yesterday,
                 # "it's 5 o'clock", "it's 20 degrees", "it's 10 pm"
                 "o'clock", oclock, degrees, minutes, pm, am]
  # A name ends before one of these ("a cup for my coffee", "the cup you saw before", "a cup
  # but it's broken" -> "cup"): what follows describes the object.
  name_cut_at: [for, with, from, that, which, who, you, i, we, he, she, they, but, because,
                since, when, where, if, not, at, "on", in, past, to]
  # A name with one of these is no name: the person is not sure what the object is ("a cup or
  # maybe a mug", "kind of like a bowl").
  hedges: [or, maybe, perhaps, probably, like, than]
  # A name with one of these inside is a clause ("actually the pot is a bowl" does not name a
  # "pot is a bowl"): the next template is tried.
  clause_verbs: [is, are, was, were, am]
  # Words before a name that make the sentence talk, not a teach (the trained parser's names
  # only: a template says its own frame): a question of place, time, reason or person asked
  # of someone ("darling where did you put my glasses"), and what the person says of the robot
  # itself ("you are a clever little robot", "you're such a good listener").
  talk_question_words: [where, when, why, who, whose]
  # A thing heard going off, pointed out in this frame, is remarked on, not shown ("that's the
  # oven timer": names.NamePolicy.heard_not_shown asks before it learns such a name).
  heard_frames: ["that is the", "that is just the", "that is only the", "that will be the",
                 "there goes the", "there is the", "that must be the", "it is the", "it is just the"]
  # Said to a person in the room: a name with one of these around it is not for the robot
  # ("no, that's the bus, honey, we have to go"; names.NamePolicy.to_someone_else).
  endearments: [honey, sweetie, sweetheart, darling, babe, kiddo, pumpkin, hun, hon, poppet,
                petal, sweetpea, munchkin, lovey, ducky, sugar]
  talk_subjects: ["you are", "you were", "you are such", "you are really", "you are so",
                  "you are the", "you are a", "you are an", "you are such a", "you are a real",
                  # a person said of: "she's a smart cookie", "he is a real gem"
                  "he is", "she is", "he was", "she was", "he is such", "she is such",
                  "he is a", "she is a", "he is the", "she is the", "he is such a",
                  "she is such a", "he is a real", "she is a real",
                  # the person said of: "i'm all ears", "we're all set"
                  "i am all", "i am a", "i am an", "i am the", "i am such a", "we are all",
                  "we are the"]
  # A name after one of these is one object of several: its last word is made singular with
  # the lexicon ("one of my socks" -> "sock"; a plural WordNet lists as its own noun stays:
  # "one of the scissors").
  partitives: ["one of", "each of", "another of", "another one of", "just one of", "two of",
               "three of", "some of", "a few of", "both of", "a couple of"]
  # A measure before "of" is part of the name, and the thing it measures is what the lexicon
  # judges ("a piece of cake", "a bar of soap", "a pair of socks": not the idiom).
  measures: [piece, bar, pair, slice, bottle, box, bag, packet, cup, glass, jar, can, tin, bunch,
             roll, tube, set, pack, bowl, plate, loaf, stick, sheet, ball, bucket, basket, carton]
  # Dropped after a partitive, before the name ("one of my three pencils" -> "pencil").
  counts: [many, several, few, "a few", both, two, three, four, five, six, seven, eight, nine,
           ten, twenty, hundred, "a hundred"]
  # Phrases said in one spelling only, so templates need fewer alternatives.
  rewrite:
    "it is name": its name
    # non-native English: "this is call a teapot"
    "is call": is called
    "are call": are called
    "this thing right here": this
    "this right here": this
    "this little guy": this
    "this little fellow": this
    "my little friend here": this
    "my little friend": this
    "this little one": this
    "this little thing": this
    "this fella": this
    "this guy": this
    "this one here": this
    "this thing here": this
    "this thing": this
    "this one": this
    "this object": this
    "this item": this
    "this here": this
    "this over here": this
    "that thing over there": that
    "that one over there": that
    "that over there": that
    "that thing": that
    "that one": that
    "that object": that
    "that item": that
    "that there": that
    "these ones": these
    "these things": these
    "these here": these
    "those ones": those
    "those things": those
    "those there": those
  # Discourse openers, stripped from the front (longest first, repeatedly) before matching,
  # while at least two words would be left ("right" alone is a confirmation, "hello robot" a
  # greeting).
  openers: [ok, okay, alright, "all right", right, so, now, look, listen, hey, hi, hello, well,
            and, see, robot, "hey robot", "ok robot", "okay robot", "hey there", "look here",
            then, please, "please remember", remember, "please note", note, "i want you to remember",
            "i want you to know", "you should know", "just so you know", "for your information",
            "please learn", learn, "learn that", "remember that", "please remember that",
            "note that", "let me tell you", "i am telling you", "i can tell you", "i tell you",
            "got it", "excuse me", "listen up", "guess what", "you see", "oh", "wow",
            "ooh", "now then", "and then", "next", "next one", "here we go", "this time",
            "one more", "another one", "here you go", "i want you to learn this", "i would like you to learn this",
            "can you learn this", "could you learn this", "please learn this", "learn this",
            "remember this", "i want you to remember this", "please remember this",
            "could you please remember that", "can you please remember that",
            "could you remember that", "can you remember that", "could you please remember",
            "yes", yeah, yep, yup, really, honestly, seriously, "trust me", "believe me"]
  # Dropped from the end before matching ("what is this please"), while words are left.
  closers: [please, "please robot", "for me please", "now please"]
  # Dropped from the front of a bare answer to "what is it?" ("it's called a pear").
  answer_prefixes: ["it is called", "it is", "that is", "this is", "it is a kind of", "i think",
                    "i think it is", "it is named", "we call it", "i call it", "call it",
                    "that is called", "this is called", "they are", "those are", "these are",
                    "that would be", "it would be", "this would be", "that will be", "it will be"]
  # Names longer than this are taken as chatter.
  max_name_words: 5

expansion_rules:
  # No "one of" or "another" here: the name keeps them, so the name cleaner sees a partitive
  # ("another of my socks" -> "sock") and drops them as determiners otherwise.
  det: "(a|an|the|my|your|his|her|our|their|some)"
  demo: "(this|that|it|the thing|the object|the one|what i am holding|the thing i am holding|the one i am holding|the thing in my hand|what i have here|what you see)"
  plural_demo: "(these|those|the things)"
  neg: "(no [no|wait|sorry|actually|no|silly|robot|buddy|dear|dummy]|wait no|nope|nah|wrong|actually|sorry|oops|wait|incorrect|not (quite|really|exactly)|that (is|was) (wrong|not right|incorrect|not correct)|you are wrong)"
  agree: "(yes [it is|that is right|that is correct|indeed|exactly|you are right|please]|yeah|yep|yup|yea|ya|sure|correct|right|exactly [that|so|right]|indeed|absolutely|of course|definitely|precisely|affirmative|true|that is (right|correct|true|it|the one)|you are right|you got it|got it|bingo|spot on|it is|that is|uh huh|mhm)"
  disagree: "(no [it is not|it is not that|that is wrong|that is not right|that is not it|way|you are wrong|not really|no|wait]|wait [wait] no|hold on no|[oops|sorry|no] that was (wrong|not right|a mistake|not it)|you got it wrong|no that was wrong|nope [wrong]|nah|wrong [answer|one]|incorrect|not (really|quite|at all|that)|it is not [that]|that is (not it|wrong|not right|incorrect|not correct)|you are wrong|negative|guess again|try again|almost|nearly|close|so close|not exactly|close but no|good try|nice try|not quite right)"
  call_verb: "(is called|is named|is known as|is what we call|is what i call|we call|i call|you call|they call|people call)"

lists:
  name:
    wildcard: true
  wrong:
    wildcard: true

intents:
  teach:
    data:
      - sentences:
          - "<demo> is [called|named] [<det>] {name}"
          - "(this|that) {wrong} (is called|is named|is known as|we call|i call) [<det>] {name}"
          # A learner's tag ("this is tomato, yes?") asks for no answer: the name is taught.
          - "<demo> is [<det>] {name} (yes|ok|okay|alright|good)"
          - "<demo> is what we call [<det>] {name}"
          # a toy or a figure named as one names a pet ("he is called mister wiggles")
          - "(he|she) is (called|named) [<det>] {name}"
          - "<demo> <call_verb> [<det>] {name}"
          - "<plural_demo> are [called|named] [<det>] {name}"
          - "<plural_demo> are what we call [<det>] {name}"
          - "i am (holding|showing you|pointing at|pointing to|carrying|holding up) [<det>] {name}"
          - "you are (looking at|seeing) [<det>] {name}"
          - "i (hold|have|got) [<det>] {name} [in my hand|in my hands]"
          - "(here is|here are|here we have|here you have|meet|behold|say hello to|say hi to|look at|check out|this is my friend) [<det>] {name}"
          - "[here is|this is|that is|it is|i have|i got] (a thing|something|an object|a thing that is|the thing) (called|named) [<det>] {name}"
          - "(i|we|you|people|they) call (this|that|it|these|those) [<det>] {name}"
          - "(the|this|that) name of (this|that|it) is [<det>] {name}"
          - "(this|that|it) is (known as|what i call|what you call) [<det>] {name}"
          - "(call|name) (this|that|it) [<det>] {name}"
          - "(this|that) is going to be [<det>] {name}"
          - "(this|that|it) (would|will) be [<det>] {name}"
          - "i (want|would like) to (show you|teach you) [<det>] {name}"
          - "let me (show you|introduce) [<det>] {name}"
          - "(there is|there are) [<det>] {name} (here|over here|over there|right here)"
      # A thing described by its looks ("this blue thing is a wall hook", "the big black one
      # is a speaker"): the description is no name. Not trained on (dialogue/train.py: the
      # tagger then took "toy robot" in "this is a toy robot" for no name).
      - sentences:
          - "(this|that|the) {wrong} (thing|one|object) [here|there] is [called|named] [<det>] {name}"
        metadata: {kind: described}
      # A bare indefinite name said with a gesture: "an orange", "look, a toy car". While the
      # robot waits for a name it is that name (the `named` trigger), as any bare answer is.
      - sentences:
          - "(a|an|another) {name}"
        metadata: {kind: bare}
  verify:
    data:
      # required_keywords: hassil skips the block when none of these is in the text (speed).
      - required_keywords: [is, are, think, say, tell, wonder, "true", recognize, know, see, call,
                            am, be, right, "yes", correct]
        sentences:
          - "is <demo> [called|named] [<det>] {name}"
          - "are <plural_demo> [<det>] {name}"
          # a negative question without its question mark ("aren't these my keys")
          - "are not <plural_demo> [<det>] {name}"
          - "is not <demo> [<det>] {name}"
          - "(is|are) (<demo>|<plural_demo>) not [<det>] {name}"
          - "(do you think|would you say|can you tell if|can you tell me if|tell me if|i wonder if|is it true that) <demo> is [<det>] {name}"
          - "(do you think|would you say) (these|those) are [<det>] {name}"
          - "is it [<det>] {name} or not"
          - "(is|are) (<demo>|<plural_demo>) [<det>] {name} or not"
          - "(do you see|can you see) [<det>] {name} [here]"
          - "would you call (this|that|it) [<det>] {name}"
          - "am i holding [<det>] {name}"
          - "(would|could|might) (this|that|it) be [<det>] {name}"
          # Tag questions: "this is a spoon, isn't it?", "that's a lamp, right?"
          - "<demo> is [<det>] {name} (is not it|is it not|right|correct|am i right|no)"
          - "(could|might|can) (this|that|it) be [<det>] {name}"
          # Negative questions ("this isn't the kettle, is it?") and a name with a tag.
          - "<demo> is not [<det>] {name} (is it|or is it|right)"
          - "(a|an|the) {name} (right|yes|correct|am i right|is it)"
  correct:
    data:
      - required_keywords: ["no", nope, nah, wrong, actually, sorry, oops, wait, incorrect, not,
                            really, fact, said, told, meant, mean, right, correct, should,
                            instead]
        sentences:
          - "<neg> <demo> is [called|named] [<det>] {name}"
          - "<neg> <plural_demo> are [<det>] {name}"
          - "<neg> (it|this|that) is not [<det>] {wrong} (it is|this is|that is|but|but it is|but rather|it is actually|it is really) [<det>] {name}"
          - "(it|this|that) is not [<det>] {wrong} (it is|this is|that is|but|but it is|but rather|it is actually|it is really) [<det>] {name}"
          - "<neg> not [<det>] {wrong} [but|but rather] <det> {name}"
          - "not <det> {wrong} [but|but rather] <det> {name}"
          - "<neg> [it is] <det> {name} not [<det>] {wrong}"
          - "<neg> (it|this|that) is (actually|really|in fact) [<det>] {name}"
          - "(it|this|that) is (actually|really|in fact) [<det>] {name}"
          - "actually [<demo> is] [<det>] {name}"
          - "[<neg>] (i said|i told you|i thought|you said) [it is|it was] [<det>] {wrong} but (it is|this is|that is|it is actually|it is really|actually it is|really it is|in fact it is) [<det>] {name}"
          - "<neg> (i said|i told you|i meant|i mean) [it is] [<det>] {name}"
          - "i meant [to say] [it is] [<det>] {name}"
          - "<neg> (you are wrong|that is wrong|wrong) (it is|this is|that is) [<det>] {name}"
          - "<neg> (it|this|that) (is|was) [<det>] {name} [actually]"
          - "<neg> <det> {name}"
          - "<neg> the right answer is [<det>] {name}"
          - "the (right|correct) (answer|name) is [<det>] {name}"
          - "(that|it|this) should be [<det>] {name}"
          - "[<neg>] [let us|please|can you|could you] (call|name) (it|this|that) [<det>] {name} instead"
          - "[<neg>] (it|this|that) (should be|is) called [<det>] {name} instead"
          - "[<neg>] make (it|this|that) [<det>] {name} instead"
      # Renaming a known object by its name, with nothing in view: "call the jar a vase".
      - required_keywords: [rename, relabel, call, name, called, named, change, actually, really,
                            today]
        sentences:
          - "[please] [can you|could you] (rename|relabel) [<det>] {wrong} (to|as|into) [<det>] {name}"
          - "[please] [can you|could you] (rename|relabel) [<det>] {wrong} [<det>] {name}"
          - "[please] [can you|could you|from now on|from today on|from today|starting today|let us] (call|name) (the|my|your) {wrong} [<det>] {name} [from now on|from now|from today|instead]"
          - "(from now on|from today on|from today|starting today) (the|my|your) {wrong} (is|will be) (called|named) [<det>] {name}"
          - "i (want|would like) (the|my|your) {wrong} to be (called|named) [<det>] {name}"
          - "(the|my|your) {wrong} (is|should be) (actually|really|in fact) [called|named] [<det>] {name}"
          - "(actually|in fact|really) (the|my|your) {wrong} (is|should be) [actually|really] [called|named] [<det>] {name}"
          - "(the|my|your) {wrong} (should be|is) (called|named) [<det>] {name} [from now on|instead]"
          - "(the|my|your) {wrong}'s (name is now|new name is|name will be) [<det>] {name}"
          - "[please] change [the name of] (the|my|your) {wrong} to [<det>] {name}"
        metadata: {kind: rename}
  query:
    data:
      - sentences:
          - "what is <demo> [called|named] [again|now|then]"
          - "how (is|are) (called|named) (this|that|it|these|those) [thing|one|object|things]"
          - "how (is|are) (this|that|it|these|those) [thing|one|object|things] (called|named)"
          - "how do (you|we|people) call (this|that|it|these|those) [thing|one|object]"
          - "what are <plural_demo> [called|named] [again]"
          - "(do you know|can you tell me|could you tell me|tell me|any idea|do you remember|can you guess|guess|you know|i wonder|would you know|remind me|would you mind telling me|could you please tell me|can you please tell me|please tell me) what <demo> is [called|named] [again]"
          - "(do you know|can you tell me|tell me|any idea) what (these|those) are"
          - "what am i (holding|showing you|pointing at|pointing to|holding up) [now|here|right now]"
          - "(tell me|can you tell me|could you tell me|do you know|any idea) what i am (holding|showing you|pointing at|pointing to|holding up) [now|here|right now]"
          - "what (object|thing|item) is (this|that|it) [one]"
          - "what (object|thing|item) am i (holding|showing you|pointing at)"
          - "what do you (call|see|think) [<demo>|this is|that is|it is|i am holding]"
          - "what would you call (this|that|it)"
          - "(name|identify|recognize) (this|that|it) [object|thing|one|for me|please]"
          - "(can|could) you (name|identify|recognize) (this|that|it) [object|thing|one|for me]"
          - "(and|what about|how about) (this|that|this one|that one|this thing|that thing|these|those|now)"
          - "[and|what about|how about|now] [this|that|it] from (above|below|behind|the (top|bottom|side|back|front|other side|left|right)|here|there|this side|that side|this angle|another angle)"
          - "what (is|was) the name of (this|that|it) [object|thing|one]"
          - "(do you know|can you tell me|tell me) (this|that) (one|object|thing)"
          - "what (is|do) you (think|reckon) (this|that|it) is"
          - "what is (it|this|that) then"
          - "(do you know|do you recognize|can you recognize|do you remember) (this|that|it|this one|that one|this thing|this object)"
          - "[do] you (recognize|recognise) [this|that|it|this one|that one]"
          - "[do] you know (it|this|that|this one|that one) [then|now]"
          - "what do we have here"
          - "(this|that|this one|that one|this thing|that thing|these|those) [then|now|here|there]"
          - "what have i got [here]"
          - "(do you know|can you tell me|can you guess|any idea) what i (have|have got|got) [here|in my hand]"
          - "(can|could) you (say|tell [me]|guess) what i am (holding|showing you) [here|now]"
          - "what is in my hand"
          - "(what is|what was|tell me|do you know|say) its name [again]"
          # a toy or a figure held up: "who's this?", "and him?"
          - "who is (this|that) [one|little guy|little one|little fellow|guy|fellow|then|now|here]"
          - "(and|what about|how about) (him|her|this guy|this little guy|this fellow)"
          - "what"
      # Which of two ("is this a mug or a cup?"): answered as "what is this?" is.
      - required_keywords: ["or"]
        sentences:
          - "(is|are) (<demo>|<plural_demo>) [<det>] {name} or [<det>] {wrong}"
          - "(would you say|do you think|can you tell if|tell me if) (<demo> is|<plural_demo> are) [<det>] {name} or [<det>] {wrong}"
  confirm:
    data:
      - sentences:
          - "<agree> [<agree>] [thank you|thanks|good|great|well done|good job|nice]"
          # An acknowledgement that opens with "no" is no denial ("no problem", "no worries").
          - "(<agree>|ok|okay) (no problem|no worries|not a problem|no bother|no trouble|no prob|no probs) [at all|robot|buddy|here you go]"
      # Said alone it is no answer to "Is it a cup?" either (kind `ack`: machine.choose_trigger
      # reads it as small talk while the robot waits for a yes or no).
      - sentences:
          - "[oh] (no problem|no worries|not a problem|no bother|no trouble|no prob|no probs) [at all|robot|buddy|here you go]"
        metadata: {kind: ack}
  deny:
    data:
      - sentences:
          - "<disagree> [<disagree>] [sorry]"
          - "(it is not|that is not|this is not|it isnt) [<det>] {wrong}"
      - sentences:
          - "[please] [can you|could you] (undo|take back|revert|cancel|scratch) (that|it|this|the last one|the last thing|what you just learned|what you learned) [please]"
          - "[please] undo"
          - "[please] forget (that|what i [just] said|what i [just] told you|[the|that] last (one|thing) [i (said|told you|showed you)])"
          - "never mind that"
          - "[oh|sorry|no|oh no|oops] [please] (do not|dont) (learn|remember|save|keep|store|memorise|memorize|write down) (that|this|it|that one|this one|what i said) [please|after all]"
          - "(never mind|forget) (that|that one|the last one) [please]"
        metadata: {kind: undo}
      # The person says two objects were mixed up ("you mixed them up, that's the kettle"):
      # a denial; before a name, a correction of kind `swap` (the conversation can relabel
      # both objects, not only the answered view).
      - sentences:
          - "[no|oh no|oops] (you|we|i) (mixed|got|have got|have mixed|confused|swapped|switched|mixed up) (them|those|these|the two|it|that|those two|these two|the two of them|both) [up|mixed up|wrong|around|backwards|back to front|muddled [up]|the wrong way [round|around]|the other way (round|around)]"
          - "[no] (they are|those are|these are) (mixed up|the other way round|the other way around|swapped)"
          - "[no] it is the other way (round|around)"
        metadata: {kind: mixed_up}
  forget:
    data:
      - required_keywords: [forget, unlearn, delete, erase, remove, drop, discard, remember,
                            remembering, recognizing, know, bin, ditch, rid, everything]
        sentences:
          - "[please] [can you|could you|would you] (forget|unlearn|delete|erase|remove|drop|discard|bin|ditch|get rid of) [about] [everything about|all about] [<det>] {name} [from your memory|from memory|please|for me|now]"
          - "(please) [forget|unlearn|delete|erase|remove|drop|discard] [about] [<det>] {name} [from your memory|from memory]"
          - "i want you to (forget|unlearn|delete|remove) [about] [<det>] {name}"
          - "(do not|dont) remember [<det>] {name} [anymore]"
          - "(you can|you may|you should) forget [about] [<det>] {name}"
          - "stop (remembering|recognizing) [<det>] {name}"
          - "you (do not|no longer) (need|have) to (know|remember) [about] [<det>] {name} [anymore|any more]"
          - "no need to (know|remember) [about] [<det>] {name} [anymore|any more]"
          - "[please] [can you|could you] forget what [<det>] {name} (is|was|looks like)"
  list:
    data:
      - sentences:
          - "what (do|did) you know [so far|now|already|about]"
          - "(what|which) (objects|things|items) (do|can|did) you (know|recognize|remember) [about] [so far|now|already]"
          - "(what|which) (objects|things|items) (have|did) i (taught|shown|teach|show) you [so far|today]"
          - "what (have|did) i (taught|teach|shown|show) you [so far|today]"
          - "[can you|could you|please] (list|name|tell me) (everything|all) you (have learned|learned|have learnt|know|remember) [so far]"
          - "(which|what) (objects|things|items) have you (learned|learnt|seen|been taught) [so far|now|already]"
          - "what have you (learned|learnt|been taught) [so far|now|already|today]"
          - "what (can|could) you (recognize|recognise|identify)"
          - "(list|name|tell me|show me|say) (everything|all the (things|objects|items)|the (things|objects|items)|all objects|what) you (know|have learned|learned|remember|recognize) [so far]"
          - "(list|name) (your|the) (objects|things|items|memory)"
          - "how many (objects|things|items) do you know"
          - "(what is|what's) in your memory"
          - "(what|which) (objects|things) are in your memory"
          - "tell me (what|everything) you (know|remember)"
          - "what do you remember"
      # A name the robot may know, asked about ("do you know the mug?", "what is a mug?"):
      # the answer says whether it is known (with an object shown, "do you know the mug?"
      # asks about that object: machine.choose_trigger makes it a verify).
      - required_keywords: [know, remember, recognize, recognise, what, seen, shown, show,
                            taught, teach, learned, learnt, learn, memory]
        sentences:
          - "(do|did) you (know|remember|recognize|recognise) [<det>] {name} [already|yet]"
          - "(can|could) you (recognize|recognise) [<det>] {name}"
          - "what is [<det>] {name}"
          - "what are {name}"
          - "(do you know|do you remember|can you tell me) what [<det>] {name} (is|are|looks like)"
          - "(have|did) you (seen|see|learned|learnt|learn|been shown|been taught) [<det>] {name} [before|yet|already|anywhere|today]"
          - "(have|did) i (shown|show|taught|teach) you [<det>] {name} [before|yet|already|today]"
          - "(is|are) [<det>] {name} (one of|among) the (things|objects) you (know|remember|have learned|learnt|learned)"
          - "(is|are) [<det>] {name} in your memory"
          - "(do you have|have you got|is there) [<det>] {name} in your memory"
      - required_keywords: [where]
        sentences:
          - "where (is|are) [<det>] {name} [now|then|gone]"
          - "where did [<det>] {name} go"
        metadata: {kind: where}
  other:
    data:
      - sentences:
          - "(hi|hello|hey|good morning|good afternoon|good evening|hello there|hi there|howdy|greetings) [robot|there|everyone|buddy]"
        metadata: {kind: greeting}
      # The person says who they are ("my name's Tom"): an introduction, not an object's name.
      - sentences:
          - "[hi|hello|hey] [robot] (my name is|i am called|call me|people call me|my friends call me) {name}"
        metadata: {kind: greeting}
      - sentences:
          - "(thanks|thank you|thank you so much|thanks a lot|cheers|many thanks|much appreciated|thank you very much) [robot|buddy|again]"
        metadata: {kind: thanks}
      - sentences:
          - "(bye|goodbye|good bye|see you|see you later|bye bye|good night|talk to you later|that is all|that is all for now|we are done|that is it for today|see ya) [robot|buddy|for now]"
          - "[thanks|thank you|ok|okay] [that is] (all|it|enough) (for today|for now|for the day)"
          - "[thanks|thank you|ok|okay] (that is all|that is it|we are done|that will be all|i am done|i have to go) [for today|for now|for the day]"
          - "(thanks|thank you) [and] (bye|goodbye|see you)"
        metadata: {kind: goodbye}
      - sentences:
          - "how are you [doing] [today|robot]"
          - "how is it going"
          - "how do you do"
          - "are you (ok|okay|alright|ready)"
          - "(nice|pleased) to meet you"
        metadata: {kind: how_are_you}
      - sentences:
          - "(good|great|nice|excellent) (job|work) [robot|buddy]"
          - "well done [robot|buddy]"
          - "(good|clever|smart) robot"
          - "(you are|this is|that is) [such] (a|my) (good|clever|smart|nice|great|brilliant) (robot|boy|girl)"
          - "you are (doing great|doing well|so smart|smart|clever|good at this|great|amazing)"
          - "(that is|you are) (awesome|brilliant|excellent|impressive)"
        metadata: {kind: praise}
      - sentences:
          - "(who|what) are you"
          - "what (can|do) you do"
          - "what is your name"
          - "help [me]"
        metadata: {kind: help}
      # The person will not or cannot name it ("never mind", "i don't know"): while the robot
      # waits for a name or a view, it stops waiting; otherwise it is small talk.
      - sentences:
          - "[oh|ok|okay|well|sorry] (never mind|forget it|forget about it|skip it|skip this one|let it be|leave it|pass)"
          - "[oh|well|sorry|hmm] (i do not know|i dunno|dunno|no idea|not sure|i am not sure|i have no idea|i have no clue|no clue|beats me|who knows) [what it is|what that is|what this is|sorry]"
        metadata: {kind: dismiss}
      # The person did not catch what the robot said: while it waits, it asks again.
      - sentences:
          - "(sorry|pardon|pardon me|excuse me|come again|say again|huh) [what]"
          - "[sorry] [can you|could you] (say that again|repeat that|repeat the question|say it again)"
          - "[sorry] (what did you say|i did not catch that|i did not hear you|i did not hear that)"
          # a yes and a no at once answers nothing: asked again ("yes and no", "partly")
          - "[well] (yes and no|yes or no|partly|half right|partly right|in a way)"
        metadata: {kind: pardon}
      # Showing the view the robot asked for ("here is the other side"): no name.
      - sentences:
          - "[and|ok|okay|sure|yes] (here is|here are|there is|there you go with) (the|its|another|the other|one more) (side|sides|back|front|top|bottom|underside|angle|view|other side|back side|other way) [of it|now|then|for you]"
          - "[and|ok|okay|sure] here you go"
        metadata: {kind: view}
      # A teach broken off before the name ("this is a ..."): the robot asks for the name.
      # "that is" and "it is" alone are a yes, so they need the article.
      - sentences:
          - "(this|this one|this thing|here) is [a|an|the|my|our|your|his|her]"
          # the next of a row, broken off ("and this is", with the next object held up)
          - "(and|next|now) (this|this one|that|that one|here) is [a|an|the|my|our|your|his|her]"
          - "(and|next|now) (these|those) are [the|my|our|your|some]"
          - "(that|that one|it|here) is (a|an|the|my|our|your|his|her)"
          - "(these|those) are [the|my|our|your|some]"
          - "i am (holding|showing you) (a|an|the|my)"
          - "(it|this|that) is called"
        metadata: {kind: unfinished}
