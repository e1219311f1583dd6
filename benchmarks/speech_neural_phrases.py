"""Teaching phrases for the neural test voice (issue 24): object names with sound-alike
neighbours ("fork"/"fort", "mouse"/"mouth", "pen"/"pan", "bowl"/"ball").

``NEURAL_HELDOUT`` (84 phrases) was written on 2026-12-18 before any change of issue 24, the
way a new user would talk to the robot, and is never tuned on: it is the number reported.
``NEURAL_DEV`` (40 phrases, other names) is the set the plausibility prior and the doubt
rule's weights were looked at on. Each entry: (what the person says, intent, label).

First run of ``NEURAL_HELDOUT`` on the unchanged code (commit c42dcdf: whisper tiny.en or
base, beam 5 re-scored by the agent, prompt, the doubt rule on the name's word confidences at
0.8), Piper en_US-joe-medium in three sox styles, each phrase streamed through
``Agent.make_transcriber()`` and ``Agent.hear``, one run at load average 3-6 (latencies
inflated by it):

    python benchmarks/speech_neural.py --variants tiny.en,base \
        --voices piper:plain,piper:fast,piper:low --noise clean,pink10

| model | style | noise | commands right | asked back | false teaches | reply ms median / p95 |
|---|---|---|---|---|---|---|
| tiny.en | plain | clean | 0.67 | 0.46 | 2 | 314 / 472 |
| tiny.en | fast | clean | 0.74 | 0.39 | 6 | 344 / 556 |
| tiny.en | low | clean | 0.63 | 0.50 | 5 | 349 / 482 |
| tiny.en | plain | pink 10 dB | 0.62 | 0.65 | 3 | 325 / 449 |
| tiny.en | fast | pink 10 dB | 0.51 | 0.55 | 6 | 323 / 420 |
| tiny.en | low | pink 10 dB | 0.49 | 0.68 | 5 | 375 / 751 |
| base | plain | clean | 0.76 | 0.35 | 2 | 412 / 557 |
| base | fast | clean | 0.73 | 0.36 | 4 | 468 / 746 |
| base | low | clean | 0.58 | 0.48 | 5 | 473 / 753 |
| base | plain | pink 10 dB | 0.69 | 0.50 | 4 | 429 / 581 |
| base | fast | pink 10 dB | 0.67 | 0.50 | 6 | 448 / 597 |
| base | low | pink 10 dB | 0.46 | 0.65 | 5 | 494 / 1253 |

(84 phrases a row; "asked back" = the share of phrases the doubt rule asks back or to be said
again: an extra turn; typed, 81 of the 84 parse right: "whistle", "ring" and "coin" are
taken for talk by the parser's lexicon, so 0.96 is this set's ceiling.)
"""

from __future__ import annotations

NEURAL_HELDOUT: list[tuple[str, str, str | None]] = [
    ("this is a fork", "teach", "fork"),
    ("this is my pen", "teach", "pen"),
    ("this is a rubber duck", "teach", "rubber duck"),
    ("this is a mouse", "teach", "mouse"),
    ("this is my backpack", "teach", "backpack"),
    ("what is this", "query", None),
    ("this is a frying pan", "teach", "frying pan"),
    ("this is a bowl", "teach", "bowl"),
    ("is this a ball", "verify", "ball"),
    ("no it's a bowl", "correct", "bowl"),
    ("this is a cap", "teach", "cap"),
    ("this is my cup", "teach", "cup"),
    ("yes", "confirm", None),
    ("this is a mug", "teach", "mug"),
    ("this is a sock", "teach", "sock"),
    ("this is a sack", "teach", "sack"),
    ("this is a clock", "teach", "clock"),
    ("this is a padlock", "teach", "padlock"),
    ("what am i holding", "query", None),
    ("this is a comb", "teach", "comb"),
    ("this is a cone", "teach", "cone"),
    ("this is a hairbrush", "teach", "hairbrush"),
    ("this is a roll of tape", "teach", "roll of tape"),
    ("no", "deny", None),
    ("this is a pear", "teach", "pear"),
    ("this is a peach", "teach", "peach"),
    ("is this a plum", "verify", "plum"),
    ("this is a phone", "teach", "phone"),
    ("this is a rope", "teach", "rope"),
    ("this is a glove", "teach", "glove"),
    ("this is a globe", "teach", "globe"),
    ("forget the globe", "forget", "globe"),
    ("this is a bell", "teach", "bell"),
    ("this is a nut", "teach", "nut"),
    ("this is a lamp", "teach", "lamp"),
    ("this is a key", "teach", "key"),
    ("what do you know", "list", None),
    ("this is a jar", "teach", "jar"),
    ("this is a vase", "teach", "vase"),
    ("this is a pot", "teach", "pot"),
    ("this is a mop", "teach", "mop"),
    ("this is a map", "teach", "map"),
    ("no it's a mat", "correct", "mat"),
    ("this is a cable", "teach", "cable"),
    ("this is a towel", "teach", "towel"),
    ("this is a shell", "teach", "shell"),
    ("this is a candle", "teach", "candle"),
    ("is this a ladle", "verify", "ladle"),
    ("this is a whistle", "teach", "whistle"),
    ("this is a kettle", "teach", "kettle"),
    ("this is a torch", "teach", "torch"),
    ("yes that's right", "confirm", None),
    ("this is a bar of soap", "teach", "bar of soap"),
    ("this is a fan", "teach", "fan"),
    ("this is a pipe", "teach", "pipe"),
    ("this is a drum", "teach", "drum"),
    ("this is a tie", "teach", "tie"),
    ("this is a toy", "teach", "toy"),
    ("this is a mitten", "teach", "mitten"),
    ("what's this", "query", None),
    ("this is a carrot", "teach", "carrot"),
    ("this is a ruler", "teach", "ruler"),
    ("this is a marker", "teach", "marker"),
    ("this is my wallet", "teach", "wallet"),
    ("this is a pillow", "teach", "pillow"),
    ("no it's a button", "correct", "button"),
    ("this is a bucket", "teach", "bucket"),
    ("this is a rake", "teach", "rake"),
    ("forget the rake", "forget", "rake"),
    ("this is a nail", "teach", "nail"),
    ("this is a bolt", "teach", "bolt"),
    ("this is a drill", "teach", "drill"),
    ("this is a cork", "teach", "cork"),
    ("this is a hose", "teach", "hose"),
    ("this is a jug", "teach", "jug"),
    ("no that's wrong", "deny", None),
    ("this is a kite", "teach", "kite"),
    ("this is a bead", "teach", "bead"),
    ("this is a ring", "teach", "ring"),
    ("this is a coin", "teach", "coin"),
    ("this is a belt", "teach", "belt"),
    ("this is a boot", "teach", "boot"),
    ("this is a ladder", "teach", "ladder"),
    ("this is a rattle", "teach", "rattle"),
]

NEURAL_DEV: list[tuple[str, str, str | None]] = [
    ("this is a spoon", "teach", "spoon"),
    ("this is a plate", "teach", "plate"),
    ("this is a bat", "teach", "bat"),
    ("this is a bag", "teach", "bag"),
    ("what is this", "query", None),
    ("this is a can", "teach", "can"),
    ("this is a brush", "teach", "brush"),
    ("this is a hat", "teach", "hat"),
    ("is this a bottle", "verify", "bottle"),
    ("no it's a whisk", "correct", "whisk"),
    ("this is a tea cup", "teach", "tea cup"),
    ("this is a pin", "teach", "pin"),
    ("yes", "confirm", None),
    ("this is a lock", "teach", "lock"),
    ("this is a log", "teach", "log"),
    ("this is a knife", "teach", "knife"),
    ("this is a pea pod", "teach", "pea pod"),
    ("this is a robe", "teach", "robe"),
    ("this is a spade", "teach", "spade"),
    ("no", "deny", None),
    ("this is a crayon", "teach", "crayon"),
    ("this is a teapot", "teach", "teapot"),
    ("this is a reel of thread", "teach", "reel of thread"),
    ("this is a tack", "teach", "tack"),
    ("this is a battery", "teach", "battery"),
    ("this is a basket", "teach", "basket"),
    ("what am i holding", "query", None),
    ("this is a saw", "teach", "saw"),
    ("this is a screw", "teach", "screw"),
    ("this is a grill pan", "teach", "grill pan"),
    ("this is a bed sheet", "teach", "bed sheet"),
    ("this is a badge", "teach", "badge"),
    ("this is a sandal", "teach", "sandal"),
    ("forget the sandal", "forget", "sandal"),
    ("this is a puzzle", "teach", "puzzle"),
    ("this is a tray", "teach", "tray"),
    ("this is a lid", "teach", "lid"),
    ("this is a cushion", "teach", "cushion"),
    ("this is a thermometer", "teach", "thermometer"),
    ("this is a paint brush", "teach", "paint brush"),
]

#: Dev phrases with a pause at a comma (round 8, written after the round-10 blind set showed
#: "look, it's a rock" split in two; none of its phrases): for the endpointer's trailing
#: silence, measured on these only.
NEURAL_DEV_PAUSES: list[tuple[str, str, str | None]] = [
    ("well, this is a plate", "teach", "plate"),
    ("okay, this is my mug", "teach", "mug"),
    ("look, it's a banana", "teach", "banana"),
    ("no, it's a knife", "correct", "knife"),
    ("hmm, this is a stapler", "teach", "stapler"),
    ("so, this is my phone", "teach", "phone"),
    ("right, this is a lemon", "teach", "lemon"),
    ("no, that's a glass", "correct", "glass"),
    ("and now, this is a remote", "teach", "remote"),
    ("oh, this is my wallet", "teach", "wallet"),
    ("see, this is a pencil", "teach", "pencil"),
    ("yes, that's right", "confirm", None),
]
