"""Is a captured name a plausible object name? WordNet 3.0's noun senses decide.

"this is my favourite", "it's a beautiful day", "that's a good question" have the shape of a
teach; their heads (favourite, day, question) are not things one holds up. WordNet files each
noun sense under a lexicographer file (``man 5 lexnames``): 06 noun.artifact, 13 noun.food,
17 noun.object, 20 noun.plant, 05 noun.animal, 27 noun.substance are objects; 28 noun.time,
10 noun.communication, 26 noun.state, 04 noun.act ... are not. The senses are listed most
frequent first, so the first sense weighs most.

The data is Debian's ``wordnet-base`` (``/usr/share/wordnet``), read in place: the sorted
``index.*`` files are binary-searched through ``mmap`` and ``data.noun`` is read at the offsets
the index gives, so :meth:`WordNetLexicon.setup` costs milliseconds and a lookup microseconds
(cached). Words WordNet does not know (brand names, toy names, other languages) pass: the
lexicon only ever stops a name it recognises as something else.
"""

from __future__ import annotations

import logging
import mmap
from enum import StrEnum
from functools import lru_cache
from pathlib import Path
from typing import Protocol

from teachbot.common import TeachbotError

__all__ = [
    "DEFAULT_WORDNET",
    "LEXICONS",
    "LexiconError",
    "NameKind",
    "NameLexicon",
    "WordNetLexicon",
    "make_lexicon",
]

log = logging.getLogger(__name__)

#: Where Debian's ``wordnet-base`` puts WordNet 3.0.
DEFAULT_WORDNET = Path("/usr/share/wordnet")

#: Lexicographer files of things a person can hold up or point at. Not 21 noun.possession
#: (coin, gift, but also share, bargain, loss) nor 10 noun.communication (letter, ticket, but
#: also question, joke): such names are asked back, never learned unasked.
OBJECT_FILES = frozenset({5, 6, 13, 17, 20, 27})
#: 18 noun.person.
PERSON_FILE = 18
#: Files with senses one may hold up besides OBJECT_FILES: possession ("coin"), body ("a
#: heart"), shape ("a star", "a cube"). A name with no sense in either is talk (issue 23).
HOLDABLE_FILES = OBJECT_FILES | frozenset({8, 21, 25})
#: written_communication.n.01: a communication sense under it is a paper one may hold
#: ("ticket", "letter", "receipt", "postcard"), unlike "joke" or "deal".
WRITTEN_SYNSETS = frozenset({6349220})
#: signaling_device.n.01, home_appliance.n.01, timepiece.n.01, alarm.n.03, doorbell.n.01: things
#: heard from another room
#: ("that's the oven timer", "that's just the washing machine", "that's the smoke alarm").
SOUNDING_SYNSETS = frozenset({4217718, 3528263, 4437953, 2694426, 3222516})
#: Files whose first sense marks a word as talk, not a thing (act, attribute, cognition,
#: communication, event, feeling, location, motive, phenomenon, process, relation, state, time).
ABSTRACT_FILES = frozenset({4, 7, 9, 10, 11, 12, 15, 16, 19, 22, 24, 26, 28})

#: Synsets of places, not things (WordNet 3.0 offsets): room.n.01 (kitchen, bedroom,
#: bathroom). A name whose commonest sense is a kind of room ("this is my kitchen") tells the
#: robot where it is, not what it sees: asked back. Not building.n.01: a temple, a house or a
#: castle is shown as a photo, a model or a toy often enough (the demo teaches a temple).
PLACE_SYNSETS = frozenset({4105893})
#: plaything.n.01: a place that is also a toy in one of its senses (dollhouse) is a thing.
TOY_SYNSETS = frozenset({3964744})
#: How far up the hypernym chain a place is looked for (kitchen -> room -> area -> ...).
_PLACE_DEPTH = 6
#: structure.n.01 (building, fort, bridge, shed) and facility.n.01 (a garrison, a station):
#: artifacts one rarely holds up or points at across a table, so a name heard as one is less
#: likely than a thing (a toy castle is said).
STRUCTURE_SYNSETS = frozenset({4341686, 3315023})  # structure.n.01, facility.n.01

#: :meth:`WordNetLexicon.object_prior`: what a sense is worth as the name of an object shown
#: to a robot, by lexicographer file (the rest, body parts and talk, are worth 0).
_THING_WORTH = {5: 1.0, 6: 1.0, 13: 1.0, 20: 1.0, 27: 1.0, 21: 0.9, 17: 0.7, 10: 0.2}
#: A building or a fort (structure.n.01 below a 06 sense) is worth this much of a thing.
_STRUCTURE_WORTH = 0.3
#: The prior is ``_PRIOR_FLOOR + _PRIOR_GAIN * share`` (at most 1), ``share`` being the
#: thing-worth of the word's uses in WordNet's sense-tagged corpus (``cntlist.rev``), with
#: one pseudo-use of its best sense: rare words (mug: no tagged use) rest on that one.
_PRIOR_FLOOR = 0.2
_PRIOR_GAIN = 1.5
#: A name WordNet does not have (a brand, a toy's name, a made-up word): not implausible,
#: but it must be heard more clearly than a common thing.
PRIOR_UNKNOWN = 0.85

#: WordNet's own detachment rules for noun plurals (morphy).
_NOUN_SUFFIXES = (("ses", "s"), ("xes", "x"), ("zes", "z"), ("ches", "ch"), ("shes", "sh"),
                  ("men", "man"), ("ies", "y"), ("s", ""))  # fmt: skip


class LexiconError(TeachbotError, ValueError):
    """A lexicon that cannot be used (its files are missing)."""


class NameKind(StrEnum):
    """What a lexicon makes of a name's head word."""

    OBJECT = "object"
    """A thing: learn it."""
    SURPRISING = "surprising"
    """Known as something else (a time, a feeling, a quality): ask before learning."""
    UNKNOWN = "unknown"
    """Not in the lexicon: a proper name, a brand; learn it."""


class NameLexicon(Protocol):
    """What the parser needs from a lexicon."""

    def setup(self) -> None: ...

    def kind(self, name: str, strict: bool = False) -> NameKind: ...

    def singular(self, word: str) -> str: ...

    def is_person(self, word: str, strict: bool = False, uncounted: bool = False) -> bool: ...

    def head(self, name: str) -> str: ...

    def thing_sense(self, word: str, within: int | None = None) -> bool: ...

    def known(self, word: str) -> bool: ...

    def holdable(self, word: str) -> bool: ...

    def counted(self, word: str) -> bool: ...

    def person_sense(self, word: str) -> bool: ...

    def animal(self, word: str) -> bool: ...

    def sounds_off(self, name: str) -> bool: ...

    def adjective(self, word: str) -> bool: ...

    def body_part(self, word: str) -> bool: ...


class WordNetLexicon:
    """WordNet 3.0 noun senses from the ``dict`` folder of a WordNet installation."""

    def __init__(self, folder: str | Path = DEFAULT_WORDNET) -> None:
        self.folder = Path(folder)
        self._maps: dict[str, mmap.mmap] = {}
        self._exceptions: dict[str, str] = {}

    def setup(self) -> None:
        """Map the index and data files; raises LexiconError naming a missing file."""
        for name in ("index.noun", "index.adj", "data.noun", "cntlist.rev", "index.adv"):
            path = self.folder / name
            if name in ("cntlist.rev", "index.adv") and not path.is_file():
                continue  # sense counts and adverbs are optional
            try:
                with path.open("rb") as f:
                    self._maps[name] = mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)
            except OSError as exc:
                raise LexiconError(
                    f"WordNet file {path} cannot be read ({exc}); install Debian's "
                    "wordnet-base or set dialogue.lexicon: none"
                ) from None
        exc_path = self.folder / "noun.exc"
        if exc_path.is_file():
            for line in exc_path.read_text(encoding="utf-8", errors="replace").splitlines():
                parts = line.split()
                if len(parts) >= 2:
                    self._exceptions[parts[0]] = parts[1]
        self._senses.cache_clear()

    def close(self) -> None:
        for m in self._maps.values():
            m.close()
        self._maps.clear()

    # -- lookups ------------------------------------------------------------------------

    def _index_line(self, file: str, lemma: str) -> bytes | None:
        """The index line of ``lemma`` (binary search over the sorted file)."""
        data = self._maps[file]
        key = lemma.encode("utf-8") + b" "
        low, high = 0, len(data)
        while low < high:
            mid = (low + high) // 2
            start = data.rfind(b"\n", 0, mid) + 1
            end = data.find(b"\n", start)
            end = len(data) if end < 0 else end
            line = data[start:end]
            if line.startswith(b"  "):  # the licence header sorts first
                low = end + 1
                continue
            if line.startswith(key):
                return line
            if line < key:
                low = end + 1
            else:
                high = start
        return None

    @lru_cache(maxsize=4096)  # noqa: B019 - one lexicon per parser, kept for its life
    def _senses(self, lemma: str) -> tuple[tuple[int, int], ...]:
        """(lexicographer file, synset offset) of each noun sense of ``lemma``, most frequent
        first."""
        line = self._index_line("index.noun", lemma)
        if line is None:
            return ()
        fields = line.split()
        count = int(fields[2])
        data = self._maps["data.noun"]
        senses = []
        for offset in fields[-count:]:
            pos = int(offset)
            file = int(data[pos : data.find(b" ", data.find(b" ", pos) + 1)].split()[1])
            senses.append((file, pos))
        return tuple(senses)

    def _hypernyms(self, offset: int) -> list[int]:
        """The synset offsets a noun synset is a kind (or an instance) of."""
        data = self._maps["data.noun"]
        line = data[offset : data.find(b"\n", offset)].split(b" | ")[0].split()
        words = int(line[3], 16)
        pointers = line[4 + 2 * words + 1 :]
        return [
            int(pointers[i + 1])
            for i in range(0, len(pointers) - 3, 4)
            if pointers[i] in (b"@", b"@i") and pointers[i + 2] == b"n"
        ]

    def _reaches(self, offset: int, targets: frozenset[int]) -> bool:
        """Whether the synset is (a kind of a kind of ...) one of ``targets``."""
        frontier: set[int] = {offset}
        seen: set[int] = set()
        for _ in range(_PLACE_DEPTH):
            if frontier & targets:
                return True
            seen |= frontier
            frontier = {h for o in frontier for h in self._hypernyms(o)} - seen
            if not frontier:
                return False
        return bool(frontier & targets)

    def _is_place(self, senses: tuple[tuple[int, int], ...]) -> bool:
        """The commonest sense is a room, and no sense is a toy."""
        return self._reaches(senses[0][1], PLACE_SYNSETS) and not any(
            self._reaches(offset, TOY_SYNSETS) for _, offset in senses
        )

    def _noun_senses(self, word: str) -> tuple[tuple[int, int], ...]:
        senses = self._senses(word)
        if senses:
            return senses
        base = self._exceptions.get(word)
        if base is not None:
            return self._senses(base)
        for suffix, repl in _NOUN_SUFFIXES:
            if word.endswith(suffix) and len(word) > len(suffix) + 1:
                senses = self._senses(word[: -len(suffix)] + repl)
                if senses:
                    return senses
        return ()

    def singular(self, word: str) -> str:
        """The singular of a plural noun ("socks" -> "sock", "knives" -> "knife"); the word
        itself when it is no plural, or when WordNet has the plural as a noun of its own
        ("glasses", "scissors", "pants": the singular could mean something else)."""
        if not self._maps:
            raise RuntimeError("WordNetLexicon.setup() has not been called")
        own = self._senses(word)
        if own and any(file in OBJECT_FILES for file, _ in own):
            return word  # "glasses", "scissors": a thing of its own
        base = self._exceptions.get(word)
        if base is not None:
            return base if self._senses(base) else word
        for suffix, repl in _NOUN_SUFFIXES:
            if word.endswith(suffix) and len(word) > len(suffix) + 1:
                base = word[: -len(suffix)] + repl
                if self._senses(base):
                    return base
        return word

    def object_prior(self, name: str) -> float:
        """How plausible ``name`` is as the name of an object a person shows a robot, in
        (0, 1]: the share of the head noun's uses in WordNet's sense-tagged corpus that are a
        thing (fork, mouse, cup: 1; a building such as "fort" counts 0.3 of a thing; body
        parts and talk nothing: "mouth" 0.3, "head" 0.3, "back" 0.5), squashed to
        ``0.2 + 1.5 * share``; :data:`PRIOR_UNKNOWN` for a name WordNet does not have. The
        head is the longest WordNet entry at the name's end, as in :meth:`kind` ("rubber
        duck" -> duck). It weighs a heard name against the recogniser's alternatives
        (``dialogue/hearing.py``); it never refuses a name."""
        if not self._maps:
            raise RuntimeError("WordNetLexicon.setup() has not been called")
        words = name.lower().replace("'", "").split()
        if not words:
            return _PRIOR_FLOOR
        if any(w.isdigit() for w in words):
            return 1.0  # "block 3": a name someone made up for a thing
        for start in range(max(0, len(words) - 3), len(words)):
            lemma = "_".join(words[start:])
            senses = self._noun_senses(lemma)
            if senses:
                return self._prior(lemma if self._senses(lemma) else self.singular(lemma), senses)
        return PRIOR_UNKNOWN

    def _prior(self, lemma: str, senses: tuple[tuple[int, int], ...]) -> float:
        # a file's worth is its senses' mean: "fort" (garrison, fortress) is no thing at all,
        # "pen" (writing tool, enclosure, ...) mostly one
        per_file: dict[int, list[float]] = {}
        for file, offset in senses:
            w = _THING_WORTH.get(file, 0.0)
            if file == 6 and self._reaches(offset, STRUCTURE_SYNSETS):
                w = _STRUCTURE_WORTH
            per_file.setdefault(file, []).append(w)
        worth = {f: sum(ws) / len(ws) for f, ws in per_file.items()}
        uses = self._tagged_uses(lemma)
        total = sum(uses.values()) + 1
        share = (sum(worth.get(f, 0.0) * n for f, n in uses.items()) + max(worth.values())) / total
        return min(1.0, _PRIOR_FLOOR + _PRIOR_GAIN * share)

    def _tagged_uses(self, lemma: str) -> dict[int, int]:
        """Tagged uses of each lexicographer file's noun senses of ``lemma`` (SemCor counts in
        ``cntlist.rev``, sorted by sense key: binary-searched like the index)."""
        data = self._maps.get("cntlist.rev")
        if data is None:
            return {}
        key = lemma.encode("utf-8") + b"%1:"
        low, high = 0, len(data)
        while low < high:  # the first line not below key
            mid = (low + high) // 2
            start = data.rfind(b"\n", 0, mid) + 1
            end = data.find(b"\n", start)
            end = len(data) if end < 0 else end
            if data[start:end] < key:
                low = end + 1
            else:
                high = start
        uses: dict[int, int] = {}
        pos = low
        while data[pos : pos + len(key)] == key:
            end = data.find(b"\n", pos)
            end = len(data) if end < 0 else end
            fields = data[pos:end].split()
            file = int(fields[0][len(key) : len(key) + 2])
            uses[file] = uses.get(file, 0) + int(fields[2])
            pos = end + 1
        return uses

    def is_person(self, word: str, strict: bool = False, uncounted: bool = False) -> bool:
        """Whether the word's commonest noun sense is a person (noun.person: friend,
        neighbour, boss, sister) that people use: a word of that synset is tagged as a person
        in WordNet's sense counts (``cntlist.rev``, as :meth:`object_prior` reads them).
        "calculator" and "toaster" list a person first too, but no one says them of one.

        ``strict``: the word itself is tagged as a person ("man", not "peeler", whose synset
        shares a person's tagged word). ``uncounted``: also a word with no tagged use at all
        whose commonest sense is a person ("flatmate": before a person's name, that is
        enough)."""
        senses = self._noun_senses(word)
        if not senses or senses[0][0] != PERSON_FILE:
            return False
        data = self._maps["data.noun"]
        offset = senses[0][1]
        fields = data[offset : data.find(b"\n", offset)].split()
        lemmas = [fields[4 + 2 * k].decode().lower() for k in range(int(fields[3], 16))]
        if uncounted and not any(self._tagged_uses(lemma) for lemma in lemmas):
            return True
        if strict:
            lemmas = [word if self._senses(word) else self.singular(word)]
        return any(self._tagged_uses(lemma).get(PERSON_FILE, 0) > 0 for lemma in lemmas)

    def thing_sense(self, word: str, within: int | None = None) -> bool:
        """Whether any noun sense of the word (of its first ``within``) is a thing one can
        hold up ("ruler": a person first, then a measuring stick; "rake"; "boxer")."""
        return any(file in OBJECT_FILES for file, _ in self._noun_senses(word)[:within])

    def holdable(self, word: str) -> bool:
        """Whether any noun sense of the word is something one may hold up (HOLDABLE_FILES:
        "coin", "star", a written paper: "ticket", besides the things of :meth:`thing_sense`)."""
        return any(
            file in HOLDABLE_FILES or (file == 10 and self._reaches(offset, WRITTEN_SYNSETS))
            for file, offset in self._noun_senses(word)
        )

    def counted(self, word: str) -> bool:
        """Whether WordNet's sense-tagged corpus has a use of the word as a noun ("jenny",
        "teddy": none; a lower-case first name after a person noun is a name, not a noun)."""
        return bool(self._tagged_uses(word if self._senses(word) else self.singular(word)))

    def known(self, word: str) -> bool:
        """Whether WordNet has the word as a noun, an adjective or an adverb (else a brand, a
        made-up name, a word it lacks)."""
        return (
            bool(self._noun_senses(word))
            or self._index_line("index.adj", word) is not None
            or self._adverb(word)
        )

    def head(self, name: str) -> str:
        """The longest WordNet noun entry at the end of a name ("teddy bear" in "old teddy
        bear", "man" in "delivery man"); the last word when WordNet has none."""
        words = name.lower().replace("'", "").split()
        for start in _ends(len(words)):
            if self._noun_senses("_".join(words[start:])):
                return " ".join(words[start:])
        return words[-1] if words else ""

    def kind(self, name: str, strict: bool = False) -> NameKind:
        """OBJECT, SURPRISING or UNKNOWN for a cleaned name ("red mug", "beautiful day").

        ``strict``: OBJECT only when the commonest sense is a thing."""
        if not self._maps:
            raise RuntimeError("WordNetLexicon.setup() has not been called")
        words = name.lower().replace("'", "").split()
        if not words:
            return NameKind.SURPRISING
        if any(w.isdigit() for w in words):
            return NameKind.UNKNOWN  # "block 3", "object number 2": a name someone made up
        if len(words) == 1 and self._index_line("index.adj", words[0]) is not None:
            # "it's red", "this one is blue": said alone, a word that is also an adjective
            # is a thing only when its commonest noun sense is one ("orange", "key")
            strict = True
        # The longest WordNet entry at the end of the name: "teddy bear", then "bear".
        for start in _ends(len(words)):
            senses = self._noun_senses("_".join(words[start:]))
            if senses:
                files = tuple(file for file, _ in senses)
                if start == 0 and self._is_place(senses):
                    return NameKind.SURPRISING  # "my kitchen": a place, not a thing
                if strict:
                    return NameKind.OBJECT if files[0] in OBJECT_FILES else NameKind.SURPRISING
                lemma = "_".join(words[start:])
                return _judge(
                    files,
                    bool(self._tagged_uses(lemma if self._senses(lemma) else self.singular(lemma))),
                )
        head = words[-1]
        if self._index_line("index.adj", head) is not None or self._adverb(head):
            return NameKind.SURPRISING  # "this is so tricky", "it's always": no thing
        return NameKind.UNKNOWN

    def _adverb(self, word: str) -> bool:
        return "index.adv" in self._maps and self._index_line("index.adv", word) is not None

    def body_part(self, word: str) -> bool:
        """Whether the word's commonest noun sense is a part of a body (08 noun.body: "knees",
        "whiskers")."""
        senses = self._noun_senses(word)
        return bool(senses) and senses[0][0] == 8

    def adjective(self, word: str) -> bool:
        """Whether WordNet has the word as an adjective ("light", "blue", "orange")."""
        return self._index_line("index.adj", word) is not None

    def sounds_off(self, name: str) -> bool:
        """Whether one of the first three senses of the name's head is a thing that is heard
        going off: a signal, an appliance, a timepiece (a timer, an alarm, a washing machine;
        not a kettle, a phone or a lamp)."""
        head = self.head(name).replace(" ", "_")
        senses = self._noun_senses(head)[:3]
        return any(f in OBJECT_FILES and self._reaches(o, SOUNDING_SYNSETS) for f, o in senses)

    def animal(self, word: str) -> bool:
        """Whether the word's commonest noun sense is an animal (05 noun.animal)."""
        senses = self._noun_senses(word)
        return bool(senses) and senses[0][0] == 5

    def person_sense(self, word: str) -> bool:
        """Whether one of the word's first four noun senses is a person, as said of one
        figuratively ("a tough cookie", "a real gem", "a hard nut"; a watch's sentry is its
        fifth). Instances (the goddess Nut, Lucy Stone) are not counted as senses."""
        data = self._maps["data.noun"]
        senses = []
        for file, offset in self._noun_senses(word):
            if b" @i " not in data[offset : data.find(b"\n", offset)]:
                senses.append(file)
        return PERSON_FILE in senses[:4]


def _ends(n: int) -> list[int]:
    """Where the WordNet entry at the end of an n-word name may start, longest first: the
    whole name (an idiom WordNet has: "water under the bridge"), then the last three words."""
    return ([0] if n > 3 else []) + list(range(max(0, n - 3), n))


def _judge(senses: tuple[int, ...], counted: bool = True) -> NameKind:
    """A noun whose senses include a thing, unless its commonest sense is clearly talk.

    ``counted``: WordNet's sense-tagged corpus has uses of the word, so its sense order says
    which sense is commonest. A word with no tagged use ("whistle": the sound, a signal, then
    the thing one blows) has its senses in an order that says little: any thing among them is
    the likely reading of a name someone shows."""
    first = senses[0]
    if first in OBJECT_FILES:
        return NameKind.OBJECT
    if not any(s in OBJECT_FILES for s in senses):
        return NameKind.SURPRISING
    if not counted:
        return NameKind.OBJECT
    if first in ABSTRACT_FILES and not any(s in OBJECT_FILES for s in senses[:2]):
        return NameKind.SURPRISING
    return NameKind.OBJECT


#: Lexicon engines by name (``dialogue.lexicon`` in the config).
LEXICONS = ("auto", "wordnet", "none")


def make_lexicon(name: str, path: str | Path | None = None) -> NameLexicon | None:
    """The lexicon the config names; ``auto`` is WordNet where it is installed, else none."""
    folder = Path(path) if path is not None else DEFAULT_WORDNET
    if name == "none":
        return None
    if name == "wordnet":
        return WordNetLexicon(folder)
    if name == "auto":
        if (folder / "index.noun").is_file():
            return WordNetLexicon(folder)
        log.warning("no WordNet at %s: object names are not checked against a lexicon", folder)
        return None
    raise LexiconError(f"unknown lexicon {name!r} (one of {', '.join(LEXICONS)})")
