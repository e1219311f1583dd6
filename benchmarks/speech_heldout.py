"""Held-out teaching phrases for the speech benchmarks (issue 11).

Written on 2026-12-16 before any whisper tuning or biasing was tried, and not tuned on: the
names are new to the project's other phrase sets (many multi-word, several rare words a
recogniser's prompt never saw). Each entry: (what the person says, intent, label).
"""

from __future__ import annotations

HELDOUT_PHRASES: list[tuple[str, str, str | None]] = [
    ("this is a hole punch", "teach", "hole punch"),
    ("this is a colander", "teach", "colander"),
    ("what is this", "query", None),
    ("this is my reading glasses case", "teach", "reading glasses case"),
    ("is this a whisk", "verify", "whisk"),
    ("no it is a ladle", "correct", "ladle"),
    ("yes", "confirm", None),
    ("this is a measuring tape", "teach", "measuring tape"),
    ("forget the colander", "forget", "colander"),
    ("what do you know", "list", None),
    ("this is a rubber duck", "teach", "rubber duck"),
    ("this is a paper clip", "teach", "paper clip"),
    ("this is an egg timer", "teach", "egg timer"),
    ("no", "deny", None),
    ("this is a pepper grinder", "teach", "pepper grinder"),
    ("this is a thermos", "teach", "thermos"),
    ("is this a sponge", "verify", "sponge"),
    ("this is a spatula", "teach", "spatula"),
    ("this is my car keys", "teach", "car keys"),
    ("this is a tape dispenser", "teach", "tape dispenser"),
    ("what am i holding", "query", None),
    ("this is a flashlight", "teach", "flashlight"),
    ("this is a garlic press", "teach", "garlic press"),
    ("no it is a grater", "correct", "grater"),
    ("this is a binder", "teach", "binder"),
    ("this is an eraser", "teach", "eraser"),
    ("forget the spatula", "forget", "spatula"),
    ("this is a cutting board", "teach", "cutting board"),
    ("this is a soup can", "teach", "soup can"),
    ("this is a mouse pad", "teach", "mouse pad"),
    ("yes that is right", "confirm", None),
    ("this is a harmonica", "teach", "harmonica"),
    ("this is a tea kettle", "teach", "tea kettle"),
    ("is this a kettle", "verify", "kettle"),
    ("this is a dust pan", "teach", "dust pan"),
    ("this is a padlock", "teach", "padlock"),
    ("this is a watering can", "teach", "watering can"),
    ("what do you see", "query", None),
    ("this is a hair dryer", "teach", "hair dryer"),
    ("this is a baseball cap", "teach", "baseball cap"),
    ("this is a cheese grater", "teach", "cheese grater"),
    ("this is a rolling pin", "teach", "rolling pin"),
    ("no that is wrong", "deny", None),
    ("this is a bicycle helmet", "teach", "bicycle helmet"),
    ("this is a lunch box", "teach", "lunch box"),
    ("this is a pencil sharpener", "teach", "pencil sharpener"),
    ("forget the padlock", "forget", "padlock"),
    ("this is a clothes peg", "teach", "clothes peg"),
]
