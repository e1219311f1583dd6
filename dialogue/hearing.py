"""How sure the robot is that it heard the words that would change its memory.

:func:`heard_score` turns the recogniser's word confidences, and the lexicon's prior for
object names, into the number the dialogue's doubt rule compares with
``dialogue.confirm_name_below`` (a turn with a name) or ``dialogue.confirm_heard_below`` (a
turn without one): below it the robot asks ("Did I hear that right: a fork?") instead of
learning. :func:`rehear` also weighs the recogniser's alternatives (Whisper's beam): a heard
name that is no likely object ("mouth", "rubber dot") is re-ranked to an alternative that is
("mouse", "rubber duck"), and such a name is always asked, never learned unheard. For a
recognised name its score is :func:`name_score`, a logistic regression fitted on the dev
phrases (:data:`NAME_WEIGHTS`) over the name's confidence, the prior, and whether the beam
agrees: a confident sound-alike the beam disputes ("fork" with "fort" below it) is asked.

It judges the words that would change memory, the name taught, corrected or forgotten, not a
doubtful "this"; without a name, or one not found among the words, the least sure word decides
(docs/speech.md). Typed text is always sure (its words carry confidence 1, and it has no
alternatives; the lexicon's prior only weighs names that came through a recogniser).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Protocol

from teachbot.dialogue.understanding import Intent, Parse
from teachbot.perception.events import Utterance
from teachbot.perception.speech.base import name_confidence

if TYPE_CHECKING:
    from teachbot.dialogue.understanding import UtteranceParser

__all__ = [
    "MARGIN_CAP",
    "NAME_WEIGHTS",
    "PLAUSIBLE",
    "ROUND6_WEIGHTS",
    "ROUND7_WEIGHTS",
    "Heard",
    "NameWeights",
    "ObjectPrior",
    "beam_margin",
    "heard_score",
    "name_features",
    "name_score",
    "plausibility",
    "rehear",
]

#: An object name whose lexicon prior reaches this is as likely as any thing; below it the
#: recogniser's confidence in the name is scaled down by ``prior / PLAUSIBLE`` (chosen on the
#: dev phrases of ``benchmarks/speech_neural_phrases.py``, docs/speech.md).
PLAUSIBLE = 0.6
#: An alternative's name replaces the heard one when its prior is higher by at least this.
RERANK_MARGIN = 0.3
#: What an alternative's name can score at most: it was not the recogniser's first choice,
#: so it is asked before it is learned (the dialogue's threshold is 0.8).
ALTERNATIVE_CAP = 0.5
#: The log-probability margin (nats) a rival of the beam is weighed at when there is none, and
#: at most: beyond it the beam's doubt is no doubt (round 7: dev margins of right names with a
#: rival had a median of about 1.5).
MARGIN_CAP = 5.0
#: Intents whose name the doubt rule weighs (the rest carry no name to learn).
_NAMED = (Intent.TEACH, Intent.CORRECT, Intent.VERIFY, Intent.FORGET)


@dataclass(frozen=True)
class NameWeights:
    """A logistic regression from :func:`name_features` to "the name was heard right",
    its intercept shifted so that the score the dialogue asks below (its
    ``confirm_name_below``, 0.8) is the operating point chosen on the dev phrases."""

    intercept: float
    confidence: float
    """On the logit of the name's probability (its words' confidences multiplied)."""
    prior: float
    """On the log of the lexicon's object prior (capped at 1)."""
    agree: float
    """On the share of the beam's other hypotheses that name the same thing."""
    rival: float
    """On the prior of the name the beam's next named command says, when it is another
    name (0 when it agrees or the beam names nothing)."""
    margin: float = 0.0
    """On how much likelier the decoder found the kept text than the beam's first named
    command with another name (log-probability difference, capped at :data:`MARGIN_CAP`;
    the cap when the beam names nothing else, 0 when it gives no scores). 0: round 6's
    score."""


#: Round 6's, fitted by ``benchmarks/speech_name_fit.py`` on the neural dev phrases only
#: (``NEURAL_DEV``, tiny.en, three styles, clean and pink 10 dB; docs/speech.md round 6).
ROUND6_WEIGHTS = NameWeights(
    intercept=-0.683, confidence=0.342, prior=0.633, agree=0.925, rival=-0.58
)
#: Round 7 (docs/speech.md): refitted on two dev dumps (``NEURAL_DEV``, tiny.en, three styles,
#: clean and pink 10 dB, 406 named turns) with the beam's margin in place of the rival's prior
#: (whose weight came out positive beside the margin: a score no one could reason about).
#: Measured, not the default: on the held-out set it asked fewer right names at 0.8 (81 of 149
#: clean, round 6's 112) but let 4 wrong names through unasked where round 6's let none, and
#: wherever it lets none through it asks more right names than round 6's does.
ROUND7_WEIGHTS = NameWeights(
    intercept=-1.232, confidence=0.316, prior=1.642, agree=0.286, rival=0.0, margin=0.348
)
#: The agent's (``dialogue/turns.py``): round 6's, the one with no wrong name learned unasked
#: on the held-out set.
NAME_WEIGHTS = ROUND6_WEIGHTS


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


def _logit(p: float) -> float:
    p = min(1.0 - 1e-3, max(1e-3, p))
    return math.log(p / (1.0 - p))


def name_features(
    utterance: Utterance, parse: Parse, parser: UtteranceParser
) -> dict[str, float] | None:
    """What :data:`NAME_WEIGHTS` weighs for a recognised turn that names an object (None
    for typed text, a turn without a name, or a parser without a lexicon's prior)."""
    lexicon = parser.lexicon
    prior = getattr(lexicon, "object_prior", None)
    if prior is None or not _is_recognised(utterance) or parse.intent not in _NAMED:
        return None
    if not parse.label:
        return None
    least = min(w.conf for w in utterance.words)
    conf = name_confidence(utterance.words, (parse.label, parse.wrong_label))
    others = [parser.parse(text) for text in utterance.alternatives]
    named = [(k, o.label) for k, o in enumerate(others) if o.intent in _NAMED and o.label]
    rival = named[0][1] if named and named[0][1] != parse.label else None
    return {
        "confidence": _logit(least if conf is None else conf),
        "prior": math.log(max(1e-3, min(1.0, float(prior(parse.label))))),
        "agree": sum(n == parse.label for _, n in named) / len(named) if named else 1.0,
        "rival": min(1.0, float(prior(rival))) if rival else 0.0,
        "margin": beam_margin(utterance, [k for k, n in named if n != parse.label]),
    }


def beam_margin(utterance: Utterance, rivals: list[int]) -> float:
    """How much likelier (in nats) the recogniser found the kept text than the first of its
    alternatives ``rivals`` (indices into ``utterance.alternatives``), in
    [-:data:`MARGIN_CAP`, :data:`MARGIN_CAP`]: the cap when there is no rival, 0 when the
    recogniser gave no scores (nothing says the rival is far, so it is taken as close).
    Negative: the rival was the likelier text (the kept one was chosen as the first command,
    or the beam's per-token ranking preferred a longer one)."""
    scores = utterance.alternative_scores
    if not rivals:
        return MARGIN_CAP
    if utterance.score is None or len(scores) != len(utterance.alternatives):
        return 0.0
    return max(-MARGIN_CAP, min(MARGIN_CAP, utterance.score - scores[rivals[0]]))


def name_score(features: dict[str, float], weights: NameWeights = NAME_WEIGHTS) -> float:
    """:data:`NAME_WEIGHTS` on :func:`name_features`: in (0, 1), compared with the
    dialogue's ``confirm_name_below`` as the old score was."""
    z = weights.intercept + sum(getattr(weights, k) * v for k, v in features.items())
    return 1.0 / (1.0 + math.exp(-z))


def rehear(
    utterance: Utterance,
    parse: Parse,
    parser: UtteranceParser,
    weights: NameWeights | None = NAME_WEIGHTS,
) -> Heard:
    """``parse`` of ``utterance`` weighed against the recogniser's alternatives with the
    parser's lexicon: the first alternative (in the beam's order) that says the same kind of
    command with a name more plausible by :data:`RERANK_MARGIN` replaces it, scored at most
    :data:`ALTERNATIVE_CAP` so the robot asks it back ("Did I hear that right: a fork?");
    otherwise the heard name with :func:`name_score` (``weights``; None: round 5's
    :func:`heard_score`, confidence times prior, which the benchmarks compare). A "this is
    my ..." the parser took for talk ("back act") is re-ranked to an alternative that is a
    teach the same way."""
    lexicon = parser.lexicon
    score = heard_score(utterance, parse, lexicon)
    features = name_features(utterance, parse, parser) if weights is not None else None
    if features is not None:
        score = name_score(features, weights or NAME_WEIGHTS)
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
