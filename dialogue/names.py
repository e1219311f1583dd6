"""The one name policy: what of a captured phrase is the object's name, and whether it is one.

Every parse that names an object goes through here: the grammar's wildcards, the trained
parser's tagged words, a bare answer. The rule (docs/dialogue.md, "Understanding"):

- the name is the noun phrase as said, lower case, without determiners, possessive
  determiners or possessors ("my mum's teapot", "the cup of my father" -> "teapot", "cup"),
  fillers, a trailing "please" or "here", or what follows it as a description ("a cup for my
  coffee", "my neighbour at the window" -> "cup", "neighbour");
- number is kept as said ("apples", "keys", "glasses"), except for one of several ("one of my
  shoes" -> "shoe", by WordNet's plural rules; a plural that is a thing of its own stays:
  "one of the scissors"); a measure is part of the name ("a bar of soap", "a pair of socks"),
  and the lexicon judges what it measures;
- a proper name is a name ("this is Quackers", "meet Mr Whiskers"), and written with a capital
  it passes the lexicon whatever the word also means; but a person noun, or one before a
  person's own name, introduces someone, not an object ("my neighbour", "my friend Tom");
- a hedge ("a cup or maybe a mug"), a comparison, talk of time or the weather ("nearly ten",
  "half past three") is no name; neither is a head the lexicon knows only as something else
  ("my favourite", "a beautiful day"): that one is asked back;
- a figure of speech is no name ("a tough cookie", "a real page turner"), nor an event ("my
  phone ringing"); the head of "N of N" is the first noun ("the tip of the iceberg"), and a
  determiner inside a name starts a clause ("the way the world works" -> "way").

The word lists are data, in the grammar's ``normalize`` section.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from functools import lru_cache
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from teachbot.dialogue.lexicon import NameKind, NameLexicon

__all__ = ["NamePolicy", "proper"]


def _phrases(norm: dict[str, Any], key: str) -> list[tuple[str, ...]]:
    """A word list of phrases, longest first."""
    return sorted((tuple(str(d).lower().split()) for d in norm.get(key, [])), key=len, reverse=True)


def _words(norm: dict[str, Any], key: str) -> frozenset[str]:
    return frozenset(str(w).lower() for w in norm.get(key, []))


class NamePolicy:
    """The name rule over the grammar's word lists and a lexicon (or none)."""

    def __init__(
        self,
        norm: dict[str, Any],
        normalize: Callable[[str], str],
        lexicon: NameLexicon | None,
    ) -> None:
        self.normalize = normalize
        self.lexicon = lexicon
        self._fillers = _words(norm, "fillers")
        self._determiners = _phrases(norm, "determiners")
        self._trailing = _phrases(norm, "trailing")
        self._not_names = _words(norm, "not_names")
        self._not_name_ends = _words(norm, "not_name_ends")
        self._not_name_starts = _words(norm, "not_name_starts")
        self._chatter_starts = _words(norm, "chatter_starts")
        self._chatter_ends = _words(norm, "chatter_ends")
        self._measures = _words(norm, "measures")
        self._name_cut_at = _words(norm, "name_cut_at")
        self._hedges = _words(norm, "hedges")
        self._clause_verbs = _words(norm, "clause_verbs")
        self._partitives = [tuple(str(w).lower().split()) for w in norm.get("partitives", [])]
        self._counts = _phrases(norm, "counts")
        self.max_name_words = int(norm.get("max_name_words", 5))
        self.determiners = frozenset(self._determiners)
        self._titles = _words(norm, "titles")
        self._character_words = _words(norm, "character_words")
        self._intensifiers = _words(norm, "intensifiers")
        self._talk_question_words = _words(norm, "talk_question_words")
        self._talk_subjects = _phrases(norm, "talk_subjects")
        self._heard_frames = _phrases(norm, "heard_frames")
        self._endearments = _words(norm, "endearments")

    def kind(self, name: str) -> NameKind:
        """What the lexicon makes of a cleaned name (UNKNOWN without a lexicon).

        A name led by an evaluative word ("best part", "good start") must be a thing in its
        commonest sense; a bare noun only needs a thing among its usual senses."""
        from teachbot.dialogue.lexicon import NameKind

        if self.lexicon is None:
            return NameKind.UNKNOWN
        return self._name_kind(name)

    @lru_cache(maxsize=4096)  # noqa: B019 - one cache per policy, kept for its life
    def _name_kind(self, name: str) -> NameKind:
        from teachbot.dialogue.lexicon import NameKind

        assert self.lexicon is not None
        words = name.split()
        if (
            len(words) > 2
            and words[1] == "of"
            and words[0] in self._measures
            and self.lexicon.kind(name) is not NameKind.SURPRISING  # the idiom "piece of cake"
        ):
            return self._name_kind(" ".join(words[2:]))  # "a bar of soap": the soap
        if self._a_person(words):
            return NameKind.SURPRISING  # "my neighbour", "my friend tom": someone, not a thing
        kind = self.lexicon.kind(name)
        of = _of_head(words)
        if of and kind is NameKind.OBJECT and self.lexicon.head(name) != name.replace("'", ""):
            # "the tip of the iceberg", "the luck of the draw": the head of "N of N" is the
            # first noun (a part of a thing is a thing: "the lid of the pot")
            kind = self.lexicon.kind(" ".join(words[:of]))
        return self._evaluated(words, kind)

    def _evaluated(self, words: list[str], kind: NameKind) -> NameKind:
        from teachbot.dialogue.lexicon import NameKind

        assert self.lexicon is not None
        if self._figure_of_speech(words):
            return NameKind.SURPRISING
        unheard = kind is NameKind.UNKNOWN and words[-1].isalpha()
        unheard = unheard and not self.lexicon.known(words[-1])  # "peasy", not "object 0"
        if (
            (kind is NameKind.OBJECT or unheard)
            and len(words) > 1
            and words[0] in self._not_names
            and self.lexicon.kind(words[-1], strict=True) is not NameKind.OBJECT
        ):
            return NameKind.SURPRISING  # "best part"; "easy peasy": a verdict, not a thing
        if (
            kind is not NameKind.SURPRISING
            and len(words) == 2
            and words[1].endswith("er")
            and self.lexicon.head(" ".join(words)) == words[1]
            and not self.lexicon.thing_sense(words[0])
            and self.lexicon.kind(words[1], strict=True) is not NameKind.OBJECT
        ):
            # "a page turner", "a crowd pleaser": a doer of something to no thing, a figure
            # of speech WordNet lacks ("a back scratcher": a back may be a thing's)
            return NameKind.SURPRISING
        return kind

    def plausible(self, name: str | None, text: str = "") -> str | None:
        """The name, or None when the lexicon takes it for something else than an object.

        A name written as a proper name in ``text`` (capitalised past the first word, as
        people type and Whisper writes "Rex", "Mr Whiskers") is a name whatever the lexicon
        knows the word as."""
        from teachbot.dialogue.lexicon import NameKind

        if name is None:
            return None
        if text and proper(name, text):
            return name
        words = name.split()
        if len(words) == 2 and words[0] in self._titles and words[1] not in self._not_names:
            return name  # "mr fluffy", "captain fluff": a title makes a proper name
        if self.kind(name) is NameKind.SURPRISING:
            if (
                self._literal_measure(name, text)
                or self._thing_with_article(name, text)
                or self.count_noun(name, text)
            ):
                return name
            return None
        return name

    def is_someone(self, name: str) -> bool:
        """Whether the name is a person noun ("daughter", "new friend")."""
        return self._a_person(name.split())

    def may_be_thing(self, name: str, someone: bool = False) -> bool:
        """Whether some noun sense of the name's head is a thing one can hold ("planter": a
        person first, then a pot), or the lexicon does not know it (a brand, a made-up name):
        such a name may be asked back or renamed to; one with no thing sense ("shame",
        "beautiful day") is chatter, and so is a person noun unless ``someone`` (a rename's
        new name: "planter")."""
        from teachbot.dialogue.lexicon import NameKind

        if self.lexicon is None:
            return True
        if not someone and self._a_person(name.split()):
            return False  # "my neighbour at the window", "my boss": someone, no question
        if self._figure_of_speech(name.split()):
            return False  # "a tough cookie", "a real eye opener": said of someone or something
        words = name.split()
        of = _of_head(words)
        head = self.lexicon.head(name)
        if of and head != name.replace("'", "") and self.lexicon.kind(name) is NameKind.OBJECT:
            head = " ".join(words[:of])  # "the tip of the iceberg": the tip ("a matter of
            # time" stays with the time, and an idiom WordNet has is judged whole)
        head = head.replace(" ", "_")
        if self.lexicon.holdable(head):
            return True
        return not self.lexicon.known(head)

    def _thing_with_article(self, name: str, text: str) -> bool:
        """ "this is a ruler", "and the rake": a person noun that is also a thing, said with
        an article, is the thing; with a possessive ("my mother", "my kid") or alone it is
        someone."""
        words = name.split()
        if self.lexicon is None or not text or not self._a_person(words):
            return False
        if len(words) != 1 or not self.lexicon.thing_sense(words[0]):
            return False
        said = self.normalize(text).split()
        return any(said[i] == words[0] and said[i - 1] in _ARTICLES for i in range(1, len(said)))

    def heard_not_shown(self, name: str, said: str) -> bool:
        """ "that's the oven timer", "that's just the washing machine", "there goes the smoke
        alarm": a thing heard going off, named in the frame that points it out ("that is the",
        not "this is the" or "that's an"), is remarked on, not shown: the robot asks before it
        learns such a name ("this is the oven timer" teaches), and so of what comes "again"."""
        words = said.split()
        if self.lexicon is None or not any(tuple(words[: len(f)]) == f for f in self._heard_frames):
            return False
        # "it's the cat again", "that's the postman again": what keeps happening, remarked on
        return words[-1] == "again" or self.lexicon.sounds_off(name)

    def to_someone_else(self, names: tuple[str | None, ...], said: str) -> bool:
        """ "no, that's the bus, honey, we have to go": a term of endearment outside the name
        ("honey", "sweetie") says the words are for a person in the room, not the robot ("this
        is honey" names the honey)."""
        inside = {w for name in names if name for w in name.split()}
        words = said.split()
        if any(w in self._endearments and w not in inside for w in words):
            return True
        for name in names:  # "that's the bus honey we have to go" (no commas): "bus honey"
            parts = (name or "").split()
            if len(parts) > 1 and parts[-1] in self._endearments:
                ends = [
                    i + len(parts) for i in range(len(words)) if words[i : i + len(parts)] == parts
                ]
                if ends and ends[0] < len(words):
                    return True
        return False

    def asked_about(self, raw: str, text: str) -> str | None:
        """The name in a question about what the robot knows ("do you know the mug?", "what
        is a mug?", "where's my phone?"): a thing's name (the policy's), else None ("what is
        the time", "what is your name", "do you know that thing")."""
        name = self.clean(raw)[0]
        first = raw.split()[:1]
        if (first and first[0] in _POINTING) or name is None or name.split()[-1] in _VAGUE:
            return None
        return self.plausible(name, text)

    def count_noun(self, name: str, text: str) -> bool:
        """ "this is a light", "a fan": a word that is also an adjective (or a word the grammar
        keeps from names: "light", "heavy") is a noun after "a" or "an", and a thing when one
        of its first three noun senses is one ("it's light", "this one is blue", "a good"
        stay no names: no article, or no thing among the usual senses)."""
        words = name.split()
        if self.lexicon is None or not text or len(words) != 1:
            return False
        if words[0] not in self._not_names and not self.lexicon.adjective(words[0]):
            return False  # "it's a deal", "a shame": judged as nouns already
        if not self.lexicon.thing_sense(words[0], within=3):
            return False
        said = self.normalize(text).split()
        return any(said[i] == words[0] and said[i - 1] in ("a", "an") for i in range(1, len(said)))

    def _literal_measure(self, name: str, text: str) -> bool:
        """ "a piece of cake" said alone, as one names what one holds up, is the cake's piece:
        the idiom needs a sentence around it ("that's a piece of cake", "it was a piece of
        cake"); "this is a piece of cake" stays asked back."""
        from teachbot.dialogue.lexicon import NameKind

        words = name.split()
        if len(words) < 3 or words[1] != "of" or words[0] not in self._measures or not text:
            return False
        said = self.normalize(text).split()
        if said[-len(words) :] != words:
            return False
        before = said[: -len(words)]
        if not all((w,) in self.determiners or w in _BARE_OPENERS for w in before):
            return False
        return self._name_kind(" ".join(words[2:])) is NameKind.OBJECT

    def clean(self, name: str) -> tuple[str | None, bool]:
        """(name, whether a None is chatter: a time, the weather, a hedge, a comparison;
        rather than a phrase of the wrong shape, such as a clause)."""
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
        possessed = len(words) > 1 and words[0].endswith("'s")
        while len(words) > 1 and words[0].endswith("'s"):
            words = words[1:]  # "my grandmother's teacup" -> "teacup"
        if possessed and len(words) == 1 and self.lexicon and self.lexicon.body_part(words[0]):
            return None, True  # "the bee's knees", "the cat's whiskers": no thing one shows
        # "the cup of my father", "the hat of Anna's": the possessor is no part of the name
        for i in range(1, len(words) - 1):
            if words[i] == "of" and (
                words[i + 1] in _POSSESSIVE_DETERMINERS or words[i + 1].endswith("'s")
            ):
                words = words[:i]
                break
        if one_of:
            count = next((c for c in self._counts if tuple(words[: len(c)]) == c), None)
            if count is not None and len(words) > len(count):
                words = words[len(count) :]  # "one of my three pencils" -> "pencils"
        if any(w in self._hedges for w in words):
            return None, True  # "a cup or maybe a mug", "kind of like a bowl": not sure what
        cut = next((i for i, w in enumerate(words) if i > 0 and w in self._name_cut_at), None)
        if cut is not None:
            words = words[:cut]  # "cup for my coffee", "cup you saw before" -> "cup"
        inner = next((i for i in range(1, len(words)) if words[i] in _CLAUSE_DETERMINERS
                      and words[i - 1] not in _PREPOSITIONS), None)  # fmt: skip
        if inner is not None:
            words = words[:inner]  # "the cup the kids use", "the way the cookie crumbles"
        if any(w in self._clause_verbs for w in words[1:-1]):
            return None, False  # "pot is a bowl": a clause, not a name
        if self._an_event(words):
            return None, True  # "my phone ringing", "the washing machine beeping"
        if not words or len(words) > self.max_name_words or tuple(words) in self._determiners:
            return None, False
        if words[-1] in self._not_name_ends or words[0] in self._not_name_starts:
            return None, False
        if words[-1].endswith("'s") or any(
            w == "and" and words[i + 1 : i + 2] in (["a"], ["an"]) for i, w in enumerate(words)
        ):
            return None, False  # "this is Tom's": whose, not what; "a phone and a charger": two
        if words[0] in self._chatter_starts or words[-1] in self._chatter_ends:
            return None, True  # "nearly ten", "half past three", "the weekend soon"
        if all(w in self._not_names for w in words):
            return None, True
        if len(words) == 1 and (words[0].endswith("ing") or self._adverb(words[0])):
            return None, True  # "this is amazing", "it's raining", "that's lovely"
        if self.lexicon is not None:
            words = self._number(words, one_of)
        return " ".join(words), False

    def _figure_of_speech(self, words: list[str]) -> bool:
        """A word of character before a noun with a person sense ("a tough cookie", "a smart
        cookie", "a hard nut": said of someone; not an animal's name, since toy animals get
        words of character: "a cheeky monkey"), or an intensifier before a noun
        that is not first of all a thing ("a real eye opener", "a total game changer"; "a real
        apple" is an apple)."""
        from teachbot.dialogue.lexicon import NameKind

        if self.lexicon is None or len(words) < 2:
            return False
        head = self.lexicon.head(" ".join(words[1:])).replace(" ", "_")
        if words[0] in self._character_words and self.lexicon.person_sense(head):
            return not self.lexicon.animal(head)  # "a cheeky monkey", "a lazy cat": toys
        return words[0] in self._intensifiers and (
            self.lexicon.kind(" ".join(words[1:]), strict=True) is not NameKind.OBJECT
        )

    def _adverb(self, word: str) -> bool:
        """An -ly word that is no thing ("lovely", "chilly"; "a dolly", "holly", "Molly"
        are names)."""
        if not word.endswith("ly"):
            return False
        if self.lexicon is None:
            return True
        return self.lexicon.known(word) and not self.lexicon.thing_sense(word)

    def _number(self, words: list[str], one_of: bool) -> list[str]:
        """One of several is named in the singular ("one of my red socks" -> "red sock"; a
        compound WordNet writes as one word too: "one of our wine glasses" -> "wine glass")."""
        assert self.lexicon is not None
        if not one_of:
            return words
        last = self.lexicon.singular(words[-1])
        if last == words[-1] and len(words) > 1:
            joined = words[-2] + words[-1]
            one = self.lexicon.singular(joined)
            if one != joined and joined.startswith(one[: len(words[-2])]):
                last = one[len(words[-2]) :]  # "wineglasses" -> "wineglass": "glass"
        return [*words[:-1], last]

    def _an_event(self, words: list[str]) -> bool:
        """A noun phrase that ends in a verb's -ing form the lexicon has no thing for ("the
        kettle boiling", "my phone ringing") says what is happening, not what is shown ("a
        rolling pin", "a spinning top" end in the thing)."""
        last = words[-1] if len(words) > 1 else ""
        if self.lexicon is None or not last.endswith("ing") or len(last) < 6:
            return False
        return not self.lexicon.thing_sense(last)

    def framed_as_talk(self, name: str, text: str) -> bool:
        """Whether the words before the name make the sentence talk rather than a teach: a
        question of place, time, reason or person ("darling where did you put my glasses"),
        the object and a preposition ("we love it on toast": what it goes with), or a
        sentence about the robot itself ("you are a clever little robot")."""
        said = self.normalize(text).split()
        want = name.split()
        start = next(
            (i for i in range(len(said) - len(want) + 1) if said[i : i + len(want)] == want), None
        )
        if start is None:
            return False
        before, after = said[:start], said[start + len(want) :]
        if any(w in self._talk_question_words for w in before):
            return True
        if before[-2:] in (["and", "a"], ["and", "an"]) or after[:2] in (
            ["and", "a"],
            ["and", "an"],
        ):
            return True  # "a phone and a charger": two things, no one name for the views
        bare = list(before)
        while bare and (bare[-1],) in self._determiners:
            bare.pop()
        if len(bare) >= 2 and bare[-1] in _PREPOSITIONS and bare[-2] in ("it", "them"):
            return True  # "we love it on toast", "I keep them in the drawer": what it goes with
        return any(
            tuple(before[-len(p) :]) == p or tuple(before[: len(p)]) == p
            for p in self._talk_subjects
            if len(before) >= len(p)
        )  # "you are a clever robot"; "she is the apple of my eye": said of a person

    def introduces_person(self, raw: str, text: str) -> bool:
        """ "my friend Tom", "my daughter, Emma": a person noun before a proper name (written
        with a capital, or unknown to the lexicon) introduces someone; "my friend the rubber
        duck" names a thing."""
        from teachbot.dialogue.lexicon import NameKind

        if self.lexicon is None:
            return False
        words = self.normalize(raw).split()
        said = self.normalize(text).split()
        # the person noun may be inside the name or just before it ("this is my friend {name}")
        for i in range(len(said) - len(words) + 1):
            if words and said[i : i + len(words)] == words:
                words = said[max(0, i - 1) : i] + words
                break
        while len(words) >= 2 and not self._person_noun(words[0]):
            words = words[1:]  # up to the person noun ("my", "the")
        if len(words) < 2 or proper(words[0], f"x {text}"):
            return False  # "meet Captain Fluff": the title is part of a proper name
        rest = " ".join(words[1:])
        if rest.split()[0] in ("the", "a", "an"):
            return False
        if proper(rest, text) or self.lexicon.kind(rest) is NameKind.UNKNOWN:
            return True
        # "my flatmate jenny": a word the tagged corpus never used as a noun, after a person
        # noun and a possessive, is the person's first name ("my baby monitor" is a thing)
        possessed = any(w in _POSSESSIVE_DETERMINERS for w in said)
        return possessed and len(words) == 2 and not self.lexicon.counted(words[1])

    def _person_noun(self, word: str) -> bool:
        """A person noun, also one WordNet lacks that ends in one ("stepdad", "workmate")."""
        assert self.lexicon is not None
        if self.lexicon.is_person(word, uncounted=True):
            return True
        if self.lexicon.known(word):
            return False
        return any(self.lexicon.is_person(word[k:], strict=True) for k in range(3, len(word) - 2))

    def _a_person(self, words: list[str]) -> bool:
        """A person noun (WordNet's commonest sense in noun.person), alone or before the
        person's own name ("neighbour", "friend tom"): someone is introduced, not a thing."""
        if self.lexicon is None:
            return False
        from teachbot.dialogue.lexicon import NameKind

        if (
            len(words) > 1
            and self.lexicon.head(" ".join(words)) == words[-1]
            and self.lexicon.is_person(words[-1], strict=True)
        ):
            return True  # "the delivery man", "my old friend": a person, however described
        people = [self.lexicon.is_person(w) for w in words]
        return any(people) and all(
            person or self.lexicon.kind(w) is NameKind.UNKNOWN
            for w, person in zip(words, people, strict=True)
        )


#: Words before a bare noun phrase that leave it bare ("and a piece of cake", "next, a bag of
#: rice").
_BARE_OPENERS = frozenset({"and", "next", "now", "ok", "okay", "so", "here", "then", "also"})

#: Articles: "a ruler" is a thing, "my ruler"... is asked.
_ARTICLES = frozenset({"a", "an", "the"})
#: First words of a name asked about that make it no name ("what is this, a pear?": a query;
#: "what is your name"; "what is that thing").
_POINTING = frozenset({"this", "that", "these", "those", "it", "your", "here", "there"})
#: Heads that point at something rather than name it ("that thing", "this one").
_VAGUE = frozenset({"thing", "things", "one", "ones", "object", "objects", "it", "this", "that",
                    "stuff", "item", "items"})  # fmt: skip

#: Determiners inside a name that start a clause about its first noun ("the way the cookie
#: crumbles", "the cup the kids use"), unless after a preposition ("the tip of the pen").
_CLAUSE_DETERMINERS = frozenset({"the", "a", "an", "my", "your", "his", "her", "our", "their"})
_PREPOSITIONS = frozenset({"of", "on", "in", "for", "with", "from", "at", "to", "under", "over",
                           "like", "and", "or", "before", "after", "behind", "into", "by",
                           "near", "about", "through", "off", "onto", "inside"})  # fmt: skip


def _of_head(words: list[str]) -> int:
    """Where "of" follows the head noun of "N of N" ("tip of the iceberg": 1), or 0 (a measure,
    "a bar of soap", is judged by what it measures before this is asked)."""
    at = next((i for i, w in enumerate(words) if w == "of"), 0)
    return at if 0 < at <= 2 and at < len(words) - 1 else 0


#: Determiners that say whose something is ("the cup of my father").
_POSSESSIVE_DETERMINERS = frozenset({"my", "your", "his", "her", "our", "their"})


def proper(name: str, text: str) -> bool:
    """Every word of the name is capitalised in the text, and not only as its first word."""
    words = re.findall(r"[\w'-]+", text)
    lowered = [w.lower() for w in words]
    parts = name.split()
    for i in range(1, len(words) - len(parts) + 1):
        if lowered[i : i + len(parts)] == parts:
            return all(w[:1].isupper() and w != "I" for w in words[i : i + len(parts)])
    return False
