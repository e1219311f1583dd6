"""The dialogue's settings: one frozen record, used by the conversation and, as its
``dialogue`` section, by the teachbot configuration file (``teachbot.agent.config``)."""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["DialogueConfig"]


@dataclass(frozen=True)
class DialogueConfig:
    """Understanding, fusion and the conversation's timing."""

    language: str = "en"
    """Grammar and replies: ``dialogue/data/grammar_<language>.yaml`` and ``replies_...``."""
    grammar: str | None = None
    """A grammar file of your own instead of the bundled one."""
    replies: str | None = None
    """A reply file of your own instead of the bundled one."""
    seed: int = 0
    """Seed of the reply choice: the same seed says the same words."""
    sure_at: float = field(default=0.67, metadata={"min": 0.0})
    """Vote share from which the robot answers outright; below it asks "am I right?"..."""
    sure_margin: float = field(default=1.5, metadata={"min": 1.0})
    """...unless the nearest other object is this many times further than the answer's."""
    gesture_before: float = field(default=3.0, metadata={"min": 0.0})
    """Seconds before an utterance in which a point or show counts for it."""
    gesture_after: float = field(default=2.0, metadata={"min": 0.0})
    """Seconds after an utterance in which a point or show counts for it."""
    view_timeout: float = field(default=5.0, metadata={"min": 0.0})
    """After "this is X" with no object seen: seconds before asking, and again before giving
    up."""
    answer_timeout: float = field(default=20.0, metadata={"min": 0.0})
    """How long "am I right?" and "what is it?" stay open."""
    confirm_heard_below: float = field(default=0.6, metadata={"min": 0.0, "max": 1.0})
    """Words heard with less speech confidence than this change no memory unchecked (a teach
    is asked back, a yes/no/correction/name/forget must be said again)."""
    confirm_name_below: float = field(default=0.8, metadata={"min": 0.0, "max": 1.0})
    """The same for a turn that names an object: the name's probability (the product of its
    words' confidences) must reach this (0.8: fewest wrong names learned unchecked on the
    dev phrases, docs/speech.md)."""
    guess_within: float = field(default=1.5, metadata={"min": 1.0})
    """A view the memory calls unknown, but nearer its best object than this many times that
    object's open-set threshold, is asked about as a guess ("I think it's a pear, am I
    right?") rather than called new: with few views an object's threshold is tight, and a
    second view of it is often just beyond (1: trust the memory's rejection as it is)."""
    lexicon: str = field(default="auto", metadata={"choices": ("auto", "wordnet", "none")})
    """What tells object names from chatter: WordNet 3.0 (Debian's wordnet-base); auto uses
    it where it is installed; none learns any name the grammar captures."""
    lexicon_path: str | None = None
    """The WordNet ``dict`` folder; None: /usr/share/wordnet."""
