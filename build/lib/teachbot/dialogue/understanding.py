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

    def as_dict(self) -> dict[str, Any]:
        """The ``teachbot parse`` JSON line."""
        return {
            "text": self.text,
            "intent": str(self.intent),
            "label": self.label,
            "confidence": round(self.confidence, 3),
        }


_PUNCTUATION = re.compile(r"[^\w\s'-]+|(?<!\w)['-]|['-](?!\w)")
#: Clauses that take back what came before them, as a denial does ("this is a cup, sorry, a mug").
_REPAIR_MARKERS = frozenset({"sorry", "oops", "wait", "i mean", "i meant", "actually", "or rather"})
#: Where one clause ends and the next begins (the separator is kept: "?" marks a question).
_CLAUSE_END = re.compile(r"([,.;:!?]+(?:\s|$))")
_APOSTROPHES = str.maketrans({"’": "'", "‘": "'", "`": "'", "´": "'"})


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
    ) -> None:
        self.language = language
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
            self._determiners = sorted(
                (tuple(str(d).lower().split()) for d in norm.get("determiners", [])),
                key=len,
                reverse=True,
            )
            self._trailing = sorted(
                (tuple(str(d).lower().split()) for d in norm.get("trailing", [])),
                key=len,
                reverse=True,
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
            self._not_names = frozenset(str(w).lower() for w in norm.get("not_names", []))
            self._not_name_ends = frozenset(str(w).lower() for w in norm.get("not_name_ends", []))
            self._not_name_starts = frozenset(
                str(w).lower() for w in norm.get("not_name_starts", [])
            )
            self._name_cut_at = frozenset(str(w).lower() for w in norm.get("name_cut_at", []))
            self._hedges = frozenset(str(w).lower() for w in norm.get("hedges", []))
            self._partitives = [tuple(str(w).lower().split()) for w in norm.get("partitives", [])]
            self._counts = sorted(
                (tuple(str(w).lower().split()) for w in norm.get("counts", [])),
                key=len,
                reverse=True,
            )
            self.max_name_words = int(norm.get("max_name_words", 5))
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
        text = _PUNCTUATION.sub(" ", text)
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

    def name_kind(self, name: str) -> NameKind:
        """What the lexicon makes of a cleaned name (UNKNOWN without a lexicon).

        A name led by an evaluative word ("best part", "good start") must be a thing in its
        commonest sense; a bare noun only needs a thing among its usual senses."""
        from teachbot.dialogue.lexicon import NameKind

        if self.lexicon is None:
            return NameKind.UNKNOWN
        return self._name_kind(name)

    @lru_cache(maxsize=4096)  # noqa: B019 - one cache per parser, kept for its life
    def _name_kind(self, name: str) -> NameKind:
        from teachbot.dialogue.lexicon import NameKind

        assert self.lexicon is not None
        kind = self.lexicon.kind(name)
        words = name.split()
        if (
            kind is NameKind.OBJECT
            and len(words) > 1
            and words[0] in self._not_names
            and self.lexicon.kind(words[-1], strict=True) is not NameKind.OBJECT
        ):
            return NameKind.SURPRISING
        return kind

    def plausible_name(self, name: str | None) -> str | None:
        """The name, or None when the lexicon takes it for something else than an object."""
        from teachbot.dialogue.lexicon import NameKind

        if name is None or self.name_kind(name) is NameKind.SURPRISING:
            return None
        return name

    def clean_name(self, name: str) -> str | None:
        """The object name from a captured phrase, or None if it is not an object name."""
        self._require_setup()
        words = [w for w in self.normalize(name).split() if w not in self._fillers]
        # "one of my socks": one of several, so the name is the singular ("sock")
        one_of = any(tuple(words[: len(p)]) == p for p in self._partitives)
        changed = True
        while words and changed:
            changed = False
            for det in self._determiners:
                if len(words) > len(det) and tuple(words[: len(det)]) == det:
                    words, changed = words[len(det) :], True
                    break
            for tail in self._trailing:
                if len(words) > len(tail) and tuple(words[-len(tail) :]) == tail:
                    words, changed = words[: -len(tail)], True
                    break
        while len(words) > 1 and words[0].endswith("'s"):
            words = words[1:]  # "my grandmother's teacup" -> "teacup"
        if one_of:
            count = next((c for c in self._counts if tuple(words[: len(c)]) == c), None)
            if count is not None and len(words) > len(count):
                words = words[len(count) :]  # "one of my three pencils" -> "pencils"
        if any(w in self._hedges for w in words):
            return None  # "a cup or maybe a mug", "kind of like a bowl": not sure what it is
        cut = next((i for i, w in enumerate(words) if i > 0 and w in self._name_cut_at), None)
        if cut is not None:
            words = words[:cut]  # "cup for my coffee", "cup you saw before" -> "cup"
        if not words or len(words) > self.max_name_words or tuple(words) in self._determiners:
            return None
        if words[-1] in self._not_name_ends:
            return None
        if words[0] in self._not_name_starts or all(w in self._not_names for w in words):
            return None
        if len(words) == 1 and (words[0].endswith("ing") or words[0].endswith("ly")):
            return None  # "this is amazing", "it's raining", "that's lovely"
        if one_of and self.lexicon is not None:
            words[-1] = self.lexicon.singular(words[-1])  # "red socks" -> "red sock"
        return " ".join(words)

    def parse_name(self, text: str) -> str | None:
        """A bare answer to "what is it?" ("a pear", "it's called a pear") -> "pear"."""
        self._require_setup()
        words = self.strip_openers(self.normalize(text[:MAX_UTTERANCE_CHARS])).split()
        for prefix in self._answer_prefixes:
            if len(words) > len(prefix) and tuple(words[: len(prefix)]) == prefix:
                words = words[len(prefix) :]
                break
        return self.plausible_name(self.clean_name(self.strip_closers(" ".join(words))))

    # -- parsing ----------------------------------------------------------------------------

    def parse(self, text: str) -> Parse:
        """The best parse of one utterance; never raises for any string.

        Punctuation (typed, or Whisper's) splits an utterance into clauses, and a name never
        runs across a clause boundary: "this is a cup, no wait, a mug" teaches "mug", not "cup
        no wait a mug". When the whole utterance matches nothing, or its name crosses a
        boundary, the clauses are parsed one by one (:meth:`_parse_clauses`)."""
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
        if whole.intent is not Intent.OTHER or whole.kind or whole.surprising:
            label = whole.label or whole.surprising
            if label is None or any(
                f" {label} " in f" {self.normalize(clause)} " for clause, _ in clauses
            ):
                return whole
            crossing = True
        else:
            crossing = False
        part = self._parse_clauses(clauses)
        if part is not None:
            return replace(part, text=text)
        return Parse(text, Intent.OTHER, None, 0.5) if crossing else whole

    def _parse_clauses(self, clauses: list[tuple[str, str]]) -> Parse | None:
        """The clause that carries the utterance, or None.

        - After the last denial ("no", "wait", "sorry"), the first naming clause wins: a
          correction of the robot when the utterance opens with the denial ("no no no, that's
          a saucepan"; "no, it's a cup, sorry, a mug" corrects to "mug"), else the person's own
          repair ("this is a cup, no wait, a mug" teaches "mug").
        - Otherwise the first teach or correction wins ("this is an apple, a red one"), then
          the last clause that means anything ("see this? it's a cheese grater"); a yes or a no
          only as the first clause ("this is it. no." is no denial: misheard words, perhaps).
        - A clause said as a question never teaches or corrects ("what is this, a pear?")."""
        parts = [self._parse_one(clause) for clause, _ in clauses]
        naming = [
            i
            for i, part in enumerate(parts)
            if part.intent in (Intent.TEACH, Intent.CORRECT) and "?" not in clauses[i][1]
        ]
        denials = [
            i
            for i, part in enumerate(parts)
            if (part.intent is Intent.DENY and not part.label)
            or self.normalize(clauses[i][0]) in _REPAIR_MARKERS
        ]
        if denials:
            # "no, pear": a bare name after a denial names the object
            for i in range(denials[0] + 1, len(parts)):
                part = parts[i]
                if i in naming or part.intent is not Intent.OTHER or part.kind or part.surprising:
                    continue
                if "?" in clauses[i][1] or i in denials:
                    continue
                if tuple(self.normalize(clauses[i][0]).split()) in self._openers:
                    continue  # "no, robot": a word said to the robot, not a name
                name = self.parse_name(clauses[i][0])
                if name is not None:
                    parts[i] = replace(part, intent=Intent.CORRECT, label=name, kind="bare")
                    naming = sorted([*naming, i])
        repaired = [d for d in denials if any(i > d for i in naming)]
        if repaired:
            i = min(i for i in naming if i > repaired[-1])  # after the last denial
            corrects_robot = denials[0] == 0  # the utterance opens by denying the robot
            return replace(parts[i], intent=Intent.CORRECT if corrects_robot else Intent.TEACH)
        if naming:
            return parts[naming[0]]
        for i in range(len(parts) - 1, -1, -1):
            part = parts[i]
            if part.intent in (Intent.TEACH, Intent.CORRECT):
                continue  # a question's name
            if part.intent in (Intent.CONFIRM, Intent.DENY) and i > 0:
                continue  # a yes or no comes first ("yes, ..."); after words, it is no answer
            if part.intent is not Intent.OTHER or part.surprising:
                return part
        return None

    def _parse_one(self, text: str) -> Parse:
        normal = self.normalize(text) if len(text) <= MAX_UTTERANCE_CHARS else ""
        normal = self.strip_closers(self.strip_openers(normal))
        if not normal:
            return Parse(text, Intent.OTHER, None, 0.5)
        if normal in self._exact:
            intent, kind = self._exact[normal]
            return Parse(text, intent, None, 1.0, kind=kind)
        from hassil import recognize_ranked

        chosen: Parse | None = None
        for result in recognize_ranked(normal, self._intents, language=self.language):
            intent = Intent(result.intent.name)
            entities = {name: e.text or str(e.value or "") for name, e in result.entities.items()}
            label = None
            if intent in NAMED_INTENTS:
                label = self.clean_name(entities.get("name", ""))
                if label is None:
                    continue  # "this is great": the name is chatter, try the next template
            wrong = self.clean_name(entities["wrong"]) if "wrong" in entities else None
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
            if (
                intent in (Intent.TEACH, Intent.CORRECT, Intent.VERIFY)
                and label is not None
                and self.plausible_name(label) is None
            ):
                if chosen is None:
                    # "this is my favourite": the shape of a teach, a name that is not a thing
                    return Parse(text, Intent.OTHER, None, 0.5, surprising=label)
                break
            if chosen is None:
                chosen = candidate
                if not (intent is Intent.DENY and wrong is not None):
                    break
            elif intent is Intent.CORRECT:
                # "it's not a cup, it's a glass": hassil prefers the one-wildcard denial,
                # but a correction that also names the right object says more.
                chosen = candidate
                break
        return chosen or Parse(text, Intent.OTHER, None, 0.5)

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


@lru_cache(maxsize=4)
def _default_parser(language: str) -> UtteranceParser:
    parser = UtteranceParser(language)
    parser.setup()
    return parser


def parse(text: str, language: str = "en") -> Parse:
    """Parse with the bundled grammar (loaded once per process)."""
    return _default_parser(language).parse(text)


def _bare_copula(words: list[str]) -> bool:
    """ "this is" alone is the end of an embedded question ("guess what this is"), so the
    opener before it stays."""
    return len(words) == 2 and words[1] in ("is", "are")
