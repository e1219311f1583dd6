"""How sure the robot is that it heard the words that would change its memory.

:func:`heard_score` turns the recogniser's word confidences, and the lexicon's prior for
object names, into the number the dialogue's doubt rule compares with
``dialogue.confirm_name_below`` (a turn with a name) or ``dialogue.confirm_heard_below`` (a
turn without one): below it the robot asks ("Did I hear that right: a fork?") instead of
learning. :func:`rehear` also weighs the recogniser's alternatives (Whisper's beam): a heard
name that is no likely object ("mouth", "rubber dot") is re-ranked to an alternative that is
("mouse", "rubber duck"), and such a name is always asked, never learned unheard.

It judges the words that would change memory, the name taught, corrected or forgotten, not a
doubtful "this"; without a name, or one not found among the words, the least sure word decides
(docs/speech.md). Typed text is always sure (its words carry confidence 1, and it has no
alternatives; the lexicon's prior only weighs names that came through a recogniser).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Protocol

from teachbot.dialogue.understanding import Intent, Parse
from teachbot.perception.events import Utterance
from teachbot.perception.speech.base import name_confidence

if TYPE_CHECKING:
    from teachbot.dialogue.understanding import UtteranceParser

__all__ = ["PLAUSIBLE", "Heard", "ObjectPrior", "heard_score", "plausibility", "rehear"]

#: An object name whose lexicon prior reaches this is as likely as any thing; below it the
#: recogniser's confidence in the name is scaled down by ``prior / PLAUSIBLE`` (chosen on the
#: dev phrases of ``benchmarks/speech_neural_phrases.py``, docs/speech.md).
PLAUSIBLE = 0.6
#: An alternative's name replaces the heard one when its prior is higher by at least this.
RERANK_MARGIN = 0.3
#: What an alternative's name can score at most: it was not the recogniser's first choice,
#: so it is asked before it is learned (the dialogue's threshold is 0.8).
ALTERNATIVE_CAP = 0.5
#: Intents whose name the doubt rule weighs (the rest carry no name to learn).
_NAMED = (Intent.TEACH, Intent.CORRECT, Intent.VERIFY, Intent.FORGET)


class ObjectPrior(Protocol):
    """What :func:`heard_score` needs from a lexicon (``WordNetLexicon.object_prior``)."""

    def object_prior(self, name: str) -> float: ...


@dataclass(frozen=True)
class Heard:
    """What was heard, as the dialogue should act on it."""

    parse: Parse
    """The parse to act on: the recogniser's best, or an alternative it was re-ranked to."""
    score: float
    """The doubt rule's number (:func:`heard_score`)."""
    reason: str
    """``heard`` (the recogniser's words and confidences), ``implausible`` (the lexicon's
    prior lowered the score) or ``alternative`` (re-ranked to a more plausible name in the
    beam)."""
    heard_as: str | None = None
    """When re-ranked: the name the recogniser put first."""


def _is_recognised(utterance: Utterance) -> bool:
    return utterance.source != "text" and bool(utterance.words)


def plausibility(name: str | None, lexicon: object | None) -> float:
    """The lexicon's prior for ``name`` as a factor in (0, 1]: 1 for a likely thing, less
    for a body part, a building, a word of talk (1 without a name, or a lexicon without an
    :class:`ObjectPrior`'s ``object_prior``)."""
    prior = getattr(lexicon, "object_prior", None)
    if not name or prior is None:
        return 1.0
    return min(1.0, float(prior(name)) / PLAUSIBLE)


def heard_score(utterance: Utterance, parse: Parse, lexicon: object | None = None) -> float:
    """The recogniser's confidence in the words of ``utterance`` that ``parse`` acts on, in
    [0, 1] (1 for typed text); with ``lexicon``, a heard name that is no likely object is
    scaled down by :func:`plausibility` ("mouth" asks back even when clearly heard)."""
    heard = name_confidence(utterance.words, (parse.label, parse.wrong_label))
    if heard is None:
        heard = min((w.conf for w in utterance.words), default=1.0)
    if lexicon is not None and _is_recognised(utterance) and parse.intent in _NAMED:
        heard *= plausibility(parse.label, lexicon)
    return heard


def rehear(utterance: Utterance, parse: Parse, parser: UtteranceParser) -> Heard:
    """``parse`` of ``utterance`` weighed against the recogniser's alternatives with the
    parser's lexicon: the first alternative (in the beam's order) that says the same kind of
    command with a name more plausible by :data:`RERANK_MARGIN` replaces it, scored at most
    :data:`ALTERNATIVE_CAP` so the robot asks it back ("Did I hear that right: a fork?");
    otherwise the heard name with :func:`heard_score`. A "this is my ..." the parser took for
    talk ("back act") is re-ranked to an alternative that is a teach the same way."""
    lexicon = parser.lexicon
    score = heard_score(utterance, parse, lexicon)
    named = parse.label if parse.intent in _NAMED else parse.surprising
    if lexicon is None or not named or not _is_recognised(utterance):
        return Heard(parse, score, "heard")
    base = plausibility(named, lexicon)
    intent = parse.intent if parse.intent in _NAMED else Intent.TEACH
    for text in utterance.alternatives:
        alt = parser.parse(text)
        if alt.intent != intent or not alt.label or alt.label == named:
            continue
        better = plausibility(alt.label, lexicon)
        if better >= base + RERANK_MARGIN:
            heard = name_confidence(utterance.words, (named,))
            doubt = 1.0 - (heard if heard is not None else 0.5)
            return Heard(
                replace(alt, text=text),
                min(ALTERNATIVE_CAP, doubt) * better,
                "alternative",
                named,
            )
    return Heard(parse, score, "implausible" if base < 1.0 else "heard")
