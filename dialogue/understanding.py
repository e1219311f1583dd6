"""Utterance understanding: text -> intent and object name, from a YAML grammar (hassil).

The grammar is data (``dialogue/data/grammar_<language>.yaml``): hassil templates for the
intents plus a ``normalize`` section (contractions, fillers, determiners, words that are never
an object name). Code here only normalises the text, asks hassil for the best-ranked match and
cleans the captured name. hassil was chosen over hand-written regexes because its templates
(optional words, alternatives, reusable rules, wildcard slots) say the same thing in a tenth of
the space and its ranking prefers the template with the most literal words.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, replace
from enum import StrEnum
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

from teachbot.common import TeachbotError

if TYPE_CHECKING:
    from teachbot.dialogue.lexicon import NameKind, NameLexicon
    from teachbot.dialogue.trained import TrainedGuess, TrainedModel

__all__ = [
    "MAX_UTTERANCE_CHARS",
    "GrammarError",
    "Intent",
    "Parse",
    "UtteranceParser",
    "parse",
]

#: Longer texts are not matched (a runaway ASR result or a pasted document): they are `other`.
MAX_UTTERANCE_CHARS = 300
#: Below this probability the trained parser's reading is not acted on: the parse is `other`
#: and the reading is kept in ``Parse.alternatives`` (fitted on issue 23's dev half).
TRAINED_FLOOR = 0.55
#: From this probability of `other` the trained parser overrules a template's name as chatter.
TRAINED_VETO = 0.85


class Intent(StrEnum):
    """What the person wants, as docs/interfaces.md lists them."""

    TEACH = "teach"
    QUERY = "query"
    VERIFY = "verify"
    CORRECT = "correct"
    CONFIRM = "confirm"
    DENY = "deny"
    FORGET = "forget"
    LIST = "list"
    OTHER = "other"


#: Intents whose parse carries an object name.
NAMED_INTENTS = frozenset({Intent.TEACH, Intent.VERIFY, Intent.CORRECT, Intent.FORGET})


#: The trained parser's classes: an intent, and the kind it implies.
_CLASSES: dict[str, tuple[Intent, str | None]] = {
    **{str(i): (i, None) for i in Intent},
    "rename": (Intent.CORRECT, "rename"),
    "undo": (Intent.DENY, "undo"),
}


class GrammarError(TeachbotError, ValueError):
    """A grammar file that cannot be used."""


@dataclass(frozen=True)
class Parse:
    """One utterance understood."""

    text: str
    """The text as heard."""
    intent: Intent
    """The best-matching intent; `other` when no template matched."""
    label: str | None
    """The object name as said, without articles, possessives or fillers; None if the intent
    names no object (or the name was rejected as chatter)."""
    confidence: float
    """How well a template fitted, in [0, 1]: 1 for a template without a wildcard, less the
    longer the wildcard's name; 0.5 when nothing matched (`other` by default)."""
    kind: str | None = None
    """A finer tag from the template's metadata (`greeting`, `thanks`, `goodbye`, `undo`, and
    `bare` for a name said alone: "an orange"; `rename` for a correction that renames a known
    object by its name: "call the jar a vase", with ``wrong_label`` the old name)."""
    wrong_label: str | None = None
    """For a correction that names the wrong object too ("it's not a cup, it's a glass"), and
    the old name of a rename ("call the jar a vase": ``jar``)."""
    surprising: str | None = None
    """A teach whose name the lexicon knows as something else ("this is my favourite"): the
    intent is then `other` and this is the name, for the robot to ask back."""
    source: str = "grammar"
    """Who understood it: ``grammar`` (a template matched) or ``trained`` (the classifier and
    the name tagger of :mod:`teachbot.dialogue.trained`, when no template matched)."""
    alternatives: tuple[tuple[str, str | None, float], ...] = ()
    """The trained parser's other readings, (intent, label, probability), most probable
    first; for a parse that fell to `other` below the trained parser's floor, its best
    readings: what the robot may ask about ("Did you want me to learn 'quackers'?")."""
    repair: str | None = None
    """``self`` when the person repaired their own words ("a cup, I mean a glass": the
    repaired clause is the parse), None otherwise. An undo is ``kind == "undo"``."""
    rejected: str | None = None
    """A name a template captured and the name policy turned down as chatter ("my neighbour
    at the window", "nearly ten"): the parse is `other`, and the trained parser may not teach
    these words either."""

    def as_dict(self) -> dict[str, Any]:
        """The ``teachbot parse`` JSON line."""
        return {
            "text": self.text,
            "intent": str(self.intent),
            "label": self.label,
            "confidence": round(self.confidence, 3),
        }


_PUNCTUATION = re.compile(r"[^\w\s'-]+|(?<!\w)['-]|['-](?!\w)")
#: Where one clause ends and the next begins (the separator is kept: "?" marks a question).
_CLAUSE_END = re.compile(r"([,.;:!?]+(?:\s|$))")
_PLURAL_POSSESSOR = re.compile(r"(\w)s'(?=\s)")
_APOSTROPHES = str.maketrans({"’": "'", "‘": "'", "`": "'", "´": "'"})
#: A word broken off ("a ba- banana", "a can of t- tea", "a sp- fork"): a hyphen then a space
#: (a compound, "t-shirt", has none); the fragment is no part of what is said.
_BROKEN_OFF = re.compile(r"\b\w+-(?=\s)")


class UtteranceParser:
    """Text -> :class:`Parse` for one language.

    ``__init__`` only records where the grammar is; :meth:`setup` reads and compiles it (about
    50 ms); :meth:`parse` then takes well under a millisecond.
    """

    def __init__(
        self,
        language: str = "en",
        grammar: str | Path | None = None,
        lexicon: str = "auto",
        lexicon_path: str | Path | None = None,
        trained: str | Path = "auto",
    ) -> None:
        self.language = language
        self.trained_name = trained
        self.model: TrainedModel | None = None
        self.grammar_path = Path(grammar) if grammar is not None else None
        self.lexicon_name = lexicon
        self.lexicon_path = lexicon_path
        self.lexicon: NameLexicon | None = None
        self._ready = False

    # -- loading ----------------------------------------------------------------------------

    def setup(self) -> None:
        """Read and compile the grammar; raises GrammarError naming the file."""
        from hassil import Intents

        from teachbot.dialogue.lexicon import make_lexicon

        self.lexicon = make_lexicon(self.lexicon_name, self.lexicon_path)
        if self.lexicon is not None:
            self.lexicon.setup()
        self.model = _load_trained(self.trained_name, self.language)
        source, data = self._read()
        _check_word_lists(source, data.get("normalize"))
        self._data = data
        intents = data.get("intents")
        if not isinstance(intents, dict):
            raise GrammarError(f"{source}: needs an 'intents' mapping")
        unknown = set(intents) - {str(i) for i in Intent}
        if unknown:
            raise GrammarError(f"{source}: unknown intents {sorted(unknown)}")
        try:
            norm = data["normalize"]
            self._contractions: dict[str, str] = {
                str(k).lower(): str(v).lower() for k, v in norm.get("contractions", {}).items()
            }
            self._rewrites = sorted(
                (
                    (tuple(str(k).lower().split()), str(v).lower().split())
                    for k, v in norm.get("rewrite", {}).items()
                ),
                key=lambda kv: len(kv[0]),
                reverse=True,
            )
            self._fillers = frozenset(str(w).lower() for w in norm.get("fillers", []))
            yeses = sorted((str(b).lower() for b in norm.get("backchannels", [])), key=len)
            self._backchannels = re.compile(
                r"\b(?:" + "|".join(re.escape(b) for b in reversed(yeses)) + r")\b"
                if yeses
                else r"(?!)"
            )
            self._openers = sorted(
                (tuple(str(d).lower().split()) for d in norm.get("openers", [])),
                key=len,
                reverse=True,
            )
            self._closers = sorted(
                (tuple(str(d).lower().split()) for d in norm.get("closers", [])),
                key=len,
                reverse=True,
            )
            self._answer_prefixes = sorted(
                (tuple(str(d).lower().split()) for d in norm.get("answer_prefixes", [])),
                key=len,
                reverse=True,
            )
            from teachbot.dialogue.names import NamePolicy

            self.names = NamePolicy(norm, self.normalize, self.lexicon)
            self.max_name_words = self.names.max_name_words
            # Templates without a {slot} go into an exact-match table, the rest to hassil.
            self._exact = self._expand_closed_templates(
                Intents.from_dict(_split_templates(data, with_slots=False))
            )
            self._intents = Intents.from_dict(_split_templates(data, with_slots=True))
        except (KeyError, TypeError, AttributeError, ValueError) as exc:
            problem = f"{type(exc).__name__}: {exc}"
            raise GrammarError(f"{source}: not a usable grammar ({problem})") from None
        self._ready = True

    @staticmethod
    def _expand_closed_templates(closed: Any) -> dict[str, tuple[Intent, str | None]]:
        """Every text a template without a wildcard accepts -> (intent, kind).

        hassil ranks a match without wildcards first anyway, so looking such texts up in a
        dict gives the same answer as matching, in microseconds instead of milliseconds.
        """
        from hassil.sample import sample_sentence

        exact: dict[str, tuple[Intent, str | None]] = {}
        rules = closed.expansion_rules
        for name, intent in closed.intents.items():
            for data in intent.data:
                kind = (data.metadata or {}).get("kind")
                for sentence in data.sentences:
                    for text in sample_sentence(sentence, {}, rules, expand_lists=False):
                        exact.setdefault(" ".join(text.split()), (Intent(name), kind))
                        if len(exact) > 1_000_000:
                            raise ValueError("closed templates expand to over a million texts")
        return exact

    @property
    def grammar(self) -> dict[str, Any]:
        """The grammar file as read (hassil's sections plus ``normalize``): the speech
        recogniser builds its dialogue grammar from the same templates."""
        self._require_setup()
        return self._data

    def _read(self) -> tuple[str, dict[str, Any]]:
        from teachbot.dialogue.datafiles import read_mapping

        return read_mapping("grammar", self.language, self.grammar_path, GrammarError)

    # -- text -------------------------------------------------------------------------------

    def normalize(self, text: str) -> str:
        """Lower case, no punctuation, contractions spelled out, fillers removed."""
        self._require_setup()
        text = unicodedata.normalize("NFKC", text).translate(_APOSTROPHES).lower()
        text = _BROKEN_OFF.sub(" ", text)
        text = _PLURAL_POSSESSOR.sub(r"\1s's", text)  # "the kids' crayons": a possessor
        text = self._backchannels.sub(" yes ", _PUNCTUATION.sub(" ", text))  # "uh huh"
        words = []
        for word in text.split():
            if word in self._fillers:
                continue
            words.extend(self._contractions.get(word, word).split())
        return " ".join(self._rewrite(words))

    def _rewrite(self, words: list[str]) -> list[str]:
        if not self._rewrites:
            return words
        out: list[str] = []
        i = 0
        while i < len(words):
            for phrase, replacement in self._rewrites:
                n = len(phrase)
                if tuple(words[i : i + n]) == phrase:
                    out.extend(replacement)
                    i += n
                    break
            else:
                out.append(words[i])
                i += 1
        return out

    def strip_openers(self, text: str) -> str:
        """Drop discourse openers ("ok so", "look", "please remember that") from the front."""
        words = text.split()
        changed = True
        while changed:
            changed = False
            for opener in self._openers:
                n = len(opener)
                rest = words[n:]
                if len(rest) >= 2 and tuple(words[:n]) == opener and not _bare_copula(rest):
                    words, changed = rest, True
                    break
        return " ".join(words)

    def strip_closers(self, text: str) -> str:
        """Drop a trailing "please" ("what is this please") while words are left."""
        words = text.split()
        changed = True
        while changed:
            changed = False
            for closer in self._closers:
                n = len(closer)
                if len(words) > n and tuple(words[-n:]) == closer:
                    words, changed = words[:-n], True
                    break
        return " ".join(words)

    @property
    def answer_prefixes(self) -> list[tuple[str, ...]]:
        """What people say before a bare answer ("it's called", "I think it's"), longest
        first."""
        self._require_setup()
        return self._answer_prefixes

    def name_kind(self, name: str) -> NameKind:
        """What the lexicon makes of a cleaned name (UNKNOWN without a lexicon)."""
        self._require_setup()
        return self.names.kind(name)

    def plausible_name(self, name: str | None, text: str = "") -> str | None:
        """The name, or None when the lexicon takes it for something else than an object
        (a proper name written with a capital in ``text`` always passes)."""
        self._require_setup()
        return self.names.plausible(name, text)

    def clean_name(self, name: str) -> str | None:
        """The object name from a captured phrase, or None if it is not an object name
        (:class:`teachbot.dialogue.names.NamePolicy`)."""
        self._require_setup()
        return self.names.clean(name)[0]

    def parse_name(self, text: str) -> str | None:
        """A bare answer to "what is it?" ("a pear", "it's called a pear") -> "pear"."""
        self._require_setup()
        words = self.strip_openers(self.normalize(text[:MAX_UTTERANCE_CHARS])).split()
        for prefix in self._answer_prefixes:
            if len(words) > len(prefix) and tuple(words[: len(prefix)]) == prefix:
                words = words[len(prefix) :]
                break
        return self.plausible_name(self.clean_name(self.strip_closers(" ".join(words))), text)

    # -- parsing ----------------------------------------------------------------------------

    def parse(self, text: str) -> Parse:
        """The best parse of one utterance; never raises for any string.

        The grammar first (:meth:`parse_grammar`); when no template matched, the trained
        parser (:meth:`parse_trained`)."""
        self._require_setup()
        if not isinstance(text, str):
            raise TypeError(f"parse() takes a string, got {type(text).__name__}")
        from teachbot.dialogue.negation import unless_negated

        parsed = None
        if len(text) <= MAX_UTTERANCE_CHARS:
            from teachbot.dialogue.repair import resolve

            parsed = resolve(text, self._parse_unrepaired, self.parse_name)
        parsed = parsed if parsed is not None else self._parse_unrepaired(text)
        words = self.normalize(text[:MAX_UTTERANCE_CHARS]).split()
        named = (parsed.label, parsed.wrong_label)
        if parsed.intent in NAMED_INTENTS and self.names.to_someone_else(named, " ".join(words)):
            return Parse(text, Intent.OTHER, None, 0.5, kind="aside", alternatives=(
                (str(parsed.intent), parsed.label, parsed.confidence),))  # fmt: skip
        return unless_negated(parsed, words)

    def _parse_unrepaired(self, text: str) -> Parse:
        grammar = self.parse_grammar(text)
        if self.model is None or len(text) > MAX_UTTERANCE_CHARS:
            return grammar
        if grammar.intent in (Intent.TEACH, Intent.CORRECT, Intent.VERIFY) and grammar.label:
            return self._vetoed(grammar)
        if grammar.intent is not Intent.OTHER or grammar.kind or grammar.surprising:
            return grammar
        trained = self.parse_trained(text)
        if grammar.rejected and (trained.intent in NAMED_INTENTS or trained.surprising):
            return grammar  # the name policy turned these words down: no other judge
        return trained

    def _vetoed(self, grammar: Parse) -> Parse:
        """A template's name that the trained parser reads as chatter ("it's a small world",
        "that's a lot of work": the shape of a teach, words no one holds up) is not taken:
        `other`, with the template's reading kept as the alternative."""
        assert self.model is not None
        if self.lexicon is None:
            return grammar  # lexicon: none learns any name a template captures
        words = (grammar.label or "").split()
        if len(words) > 1 and words[0].isalpha() and any(c.isdigit() for c in words[-1]):
            return grammar  # "object 0", "block 3": a name someone numbered, never chatter
        text = grammar.text
        # the clause that named it is judged, not an afterthought ("a candle, a scented one")
        clauses = [c for c in _CLAUSE_END.split(text) if c.strip() and not _CLAUSE_END.fullmatch(c)]
        named = [c for c in clauses if f" {grammar.label} " in f" {self.normalize(c)} "]
        guess = self._guess(named[0] if len(clauses) > 1 and named else text)
        cls, p = guess.intents[0]
        if cls != "other" or p < TRAINED_VETO:
            return grammar
        reading = (str(grammar.intent), grammar.label, 1.0 - p)
        return Parse(text, Intent.OTHER, None, p, source="trained", alternatives=(reading,))

    def parse_trained(self, text: str) -> Parse:
        """The trained parser's reading: its most probable class with the tagged name cleaned
        by the one name policy (:meth:`clean_name`) and checked by the lexicon; `other`, with
        the readings kept as ``alternatives``, below :data:`TRAINED_FLOOR`."""
        self._require_setup()
        if self.model is None:
            raise RuntimeError("this parser has no trained model (trained='none')")
        guess = self._guess(text)
        name = self.clean_name(guess.name) if guess.name else None
        wrong = self.clean_name(guess.wrong) if guess.wrong else None
        readings: list[tuple[str, str | None, float]] = []
        for cls, p in guess.intents:
            intent, _ = _CLASSES.get(cls, (Intent.OTHER, None))
            if len(readings) < 3 and all(r[0] != intent for r in readings):
                readings.append((str(intent), name if intent in NAMED_INTENTS else None, p))
        cls, p = guess.intents[0]
        intent, kind = _CLASSES.get(cls, (Intent.OTHER, None))
        other = Parse(text, Intent.OTHER, None, 1.0 - p, source="trained",
                      alternatives=tuple(readings))  # fmt: skip
        if intent is Intent.OTHER or p < TRAINED_FLOOR:
            return other
        label = None
        if intent in NAMED_INTENTS:
            if name is None:
                return other
            if intent is not Intent.FORGET and self.names.framed_as_talk(name, text):
                return other  # "where did you put my glasses", "you are a clever robot"
            if not any(f" {name} " in f" {self.normalize(c)} " for c in _CLAUSE_END.split(text)):
                return other  # "it's the news, shush": a name never runs across a comma
            if self.plausible_name(name, text) is None:
                if intent is Intent.FORGET or not self.names.may_be_thing(name):
                    return replace(other, rejected=name)
                return replace(other, surprising=name)
            label = name
        if kind == "rename" and (wrong is None or wrong == label):
            kind, wrong = None, None
        return Parse(text, intent, label, p, kind=kind, wrong_label=wrong if kind else None,
                     source="trained", alternatives=tuple(readings[1:]))  # fmt: skip

    def _guess(self, text: str) -> TrainedGuess:
        from teachbot.dialogue.trained import capitals

        assert self.model is not None
        words = self.normalize(text[:MAX_UTTERANCE_CHARS]).split()
        return self.model.guess(words, text.rstrip().endswith("?"), capitals(words, text))

    def parse_grammar(self, text: str) -> Parse:
        """The grammar's parse of one utterance.

        Punctuation (typed, or Whisper's) splits an utterance into clauses, and a name never
        runs across a clause boundary: "this is a cup, no wait, a mug" teaches "mug", not "cup
        no wait a mug". When the whole utterance matches nothing, or its name crosses a
        boundary, the clauses are parsed one by one
        (:func:`teachbot.dialogue.clauses.parse_clauses`)."""
        self._require_setup()
        if not isinstance(text, str):
            raise TypeError(f"parse() takes a string, got {type(text).__name__}")
        whole = self._parse_one(text)
        if len(text) > MAX_UTTERANCE_CHARS:
            return whole
        pieces = _CLAUSE_END.split(text)
        clauses = [(pieces[i], pieces[i + 1] if i + 1 < len(pieces) else "")
                   for i in range(0, len(pieces), 2) if pieces[i].strip()]  # fmt: skip
        if len(clauses) < 2:
            return whole
        from teachbot.dialogue.clauses import appositive

        return appositive(self, self._parse_split(text, whole, clauses), clauses)

    def _parse_split(self, text: str, whole: Parse, clauses: list[tuple[str, str]]) -> Parse:
        if whole.intent is not Intent.OTHER or whole.kind or whole.surprising:
            label = whole.label or whole.surprising
            if label is None or any(
                f" {label} " in f" {self.normalize(clause)} " for clause, _ in clauses
            ):
                return whole
            crossing = True
        else:
            crossing = False
        from teachbot.dialogue.clauses import parse_clauses

        part = parse_clauses(self, clauses)
        if part is not None:
            return replace(part, text=text)
        return Parse(text, Intent.OTHER, None, 0.5) if crossing else whole

    def _parse_one(self, text: str) -> Parse:
        normal = self.normalize(text) if len(text) <= MAX_UTTERANCE_CHARS else ""
        normal = self.strip_closers(self.strip_openers(normal))
        if not normal:
            return Parse(text, Intent.OTHER, None, 0.5)
        whole = self._exact.get(self.strip_closers(self.normalize(text)))
        if normal not in self._exact and whole is not None and whole[1] == "pardon":
            return Parse(text, whole[0], None, 1.0, kind="pardon")  # "yes and no": no opener
        if normal in self._exact:
            intent, kind = self._exact[normal]
            if kind == "praise" and whole is not None and whole[0] is Intent.CONFIRM:
                intent, kind = whole  # "yes, good job": the yes answers, the praise adds
            return Parse(text, intent, None, 1.0, kind=kind)
        from hassil import recognize_ranked

        chosen: Parse | None = None
        rejected: str | None = None
        for result in recognize_ranked(normal, self._intents, language=self.language):
            intent = Intent(result.intent.name)
            entities = {name: e.text or str(e.value or "") for name, e in result.entities.items()}
            label = None
            raw = ""
            if intent in NAMED_INTENTS:
                raw = entities.get("name", "")
                if intent is Intent.VERIFY:
                    raw = _HEDGE_FIRST.sub("", raw)  # "is this maybe the toy car?"
                label, chatter = self.names.clean(raw)
                if label is None and self.names.count_noun(raw.strip(), text):
                    label, chatter = raw.strip(), False  # "this is a light": a noun
                if label is not None and self.names.introduces_person(raw, text):
                    label, chatter = None, True
                if label is None:
                    rejected = rejected or (raw if chatter else None)
                    continue  # "this is great": the name is chatter, try the next template
            if intent is Intent.LIST and "name" in entities:
                label = self.names.asked_about(entities["name"], text)
                if label is None:
                    continue  # "what is the time", "what is that thing": no name it may know
            wrong = self.clean_name(entities["wrong"]) if "wrong" in entities else None
            if intent is Intent.QUERY and "wrong" in entities and wrong in (None, "not"):
                continue  # "is it a mug or not" asks about the mug (verify)
            if intent is Intent.DENY and "wrong" in entities and wrong is None:
                continue  # "it is not raining" is not a denial of an object
            metadata = result.intent_metadata or {}
            if metadata.get("kind") == "rename" and (wrong is None or wrong == label):
                continue  # "call it a vase" names no object to rename: a plain correction
            candidate = Parse(
                text,
                intent,
                label,
                self._confidence(label),
                kind=metadata.get("kind"),
                wrong_label=wrong,
            )
            if intent is Intent.TEACH and label and self.names.heard_not_shown(label, normal):
                return Parse(text, Intent.OTHER, None, 0.5, surprising=label)  # a timer going off
            if (
                intent in (Intent.TEACH, Intent.CORRECT, Intent.VERIFY)
                and label is not None
                and self.plausible_name(label, text) is None
                and not (
                    candidate.kind == "rename" and self.names.may_be_thing(label, someone=True)
                )
            ):
                if chosen is None:
                    if not self.names.may_be_thing(label):
                        # "what a shame", "a beautiful day": no sense of it is a thing, so
                        # the robot does not ask whether it is called that
                        return Parse(text, Intent.OTHER, None, 0.5, rejected=label)
                    # "this is my favourite": the shape of a teach, a name that is not a thing
                    return Parse(text, Intent.OTHER, None, 0.5, surprising=label)
                break
            if chosen is None:
                chosen = candidate
                if not (intent is Intent.DENY and wrong is not None) and not (
                    intent is Intent.CORRECT and wrong is None and " but " in f" {raw} "
                ):
                    break  # (a correction cut at "but" may be "I said cup but it's a glass")
            elif intent is Intent.CORRECT:
                # "it's not a cup, it's a glass": hassil prefers the one-wildcard denial,
                # but a correction that also names the right object says more.
                chosen = candidate
                break
        return chosen or Parse(text, Intent.OTHER, None, 0.5, rejected=rejected)

    def _confidence(self, label: str | None) -> float:
        if label is None:
            return 1.0
        extra_words = max(0, len(label.split()) - 2)
        return max(0.5, 0.9 - 0.1 * extra_words)

    def _require_setup(self) -> None:
        if not self._ready:
            raise RuntimeError("UtteranceParser.setup() has not been called")


def _check_word_lists(source: str, normalize: Any) -> None:
    """YAML reads a bare yes/no/true/on as a boolean: insist on strings in the word lists."""
    if not isinstance(normalize, dict):
        raise GrammarError(f"{source}: needs a 'normalize' mapping")
    for key, value in normalize.items():
        words: list[Any]
        if isinstance(value, dict):
            words = [w for pair in value.items() for w in pair]
        elif isinstance(value, list):
            words = value
        else:
            continue
        for word in words:
            if not isinstance(word, str):
                raise GrammarError(
                    f"{source}: normalize.{key}: {word!r} is not text (quote it: YAML "
                    "reads bare yes, no, true and on as booleans)"
                )


def _split_templates(grammar: dict[str, Any], with_slots: bool) -> dict[str, Any]:
    """The hassil part of the grammar, keeping only the sentences with (or without) a slot."""
    intents: dict[str, Any] = {}
    for name, intent in grammar["intents"].items():
        blocks = []
        for block in intent["data"]:
            sentences = [s for s in block["sentences"] if ("{" in s) == with_slots]
            if sentences:
                blocks.append({**block, "sentences": sentences})
        if blocks:
            intents[name] = {**intent, "data": blocks}
    return {
        "language": grammar["language"],
        "intents": intents,
        "lists": grammar.get("lists", {}),
        "expansion_rules": grammar.get("expansion_rules", {}),
    }


def _load_trained(name: str | Path, language: str) -> TrainedModel | None:
    """The trained parser the config names: ``auto`` the bundled one where this language has
    one, ``none`` no trained parser (the grammar alone), else a file of your own."""
    from teachbot.dialogue.trained import load_model, model_path

    if str(name) == "none":
        return None
    if str(name) == "auto":
        path = model_path(language)
        return load_model(path) if path is not None else None
    return load_model(name)


@lru_cache(maxsize=4)
def _default_parser(language: str) -> UtteranceParser:
    parser = UtteranceParser(language)
    parser.setup()
    return parser


def parse(text: str, language: str = "en") -> Parse:
    """Parse with the bundled grammar (loaded once per process)."""
    return _default_parser(language).parse(text)


#: A hedge before the name of a question softens the question, not the name.
_HEDGE_FIRST = re.compile(r"^\s*(maybe|perhaps|possibly|probably)\s+")


def _bare_copula(words: list[str]) -> bool:
    """ "this is" alone is the end of an embedded question ("guess what this is"), so the
    opener before it stays."""
    return len(words) == 2 and words[1] in ("is", "are")
