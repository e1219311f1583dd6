"""How sure the robot is that it heard the words that would change its memory.

One function, :func:`heard_score`, turns the recogniser's word confidences (and what else the
recogniser offers with an utterance) into the number the dialogue's doubt rule compares with
``dialogue.confirm_name_below`` (a turn with a name) or ``dialogue.confirm_heard_below`` (a turn
without one): below it the robot asks ("Did you say fork?") instead of learning.

It judges the words that would change memory, the name taught, corrected or forgotten, not a
doubtful "this"; without a name, or one not found among the words, the least sure word decides
(docs/speech.md). Typed text is always sure (its words carry confidence 1).
"""

from __future__ import annotations

from teachbot.dialogue.understanding import Parse
from teachbot.perception.events import Utterance
from teachbot.perception.speech.base import name_confidence

__all__ = ["heard_score"]


def heard_score(utterance: Utterance, parse: Parse) -> float:
    """The recogniser's confidence in the words of ``utterance`` that ``parse`` acts on, in
    [0, 1] (1 for typed text)."""
    heard = name_confidence(utterance.words, (parse.label, parse.wrong_label))
    if heard is None:
        heard = min((w.conf for w in utterance.words), default=1.0)
    return heard
