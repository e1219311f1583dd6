"""Words that sound like a heard word: one phoneme apart in the CMU pronouncing dictionary.

Whisper's beam often holds no rival for a misheard name ("pen" for "pin", "road" for "robe":
every hypothesis says the same word), so the dialogue cannot tell a confident sound-alike
from a clear name by the beam alone (docs/speech.md, round 7). :class:`SoundAlikes` lists the
words one phoneme (substituted, added or dropped) away from a word, from the copy of
CMUdict that pocketsphinx ships (``pocketsphinx/model/en-us/cmudict-en-us.dict``, 134,860
entries; no other dictionary is installed); the whisper engine then asks its own decoder how
likely each is in the name's place (``WhisperRecognizer.soundalikes``).

The index holds only the words ``keep`` lets through (the dialogue's: plausible object
names), so it stays small (about 9,000 words, a fraction of a second to build).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

from teachbot.perception.speech.audio import AudioError

__all__ = ["SoundAlikes", "cmudict_path"]


def cmudict_path() -> Path:
    """pocketsphinx's US-English CMUdict (AudioError when pocketsphinx is not installed)."""
    try:
        import pocketsphinx
    except ImportError:
        raise AudioError(
            "sound-alike names need pocketsphinx's CMUdict (pip install pocketsphinx)"
        ) from None
    path = Path(pocketsphinx.get_model_path()) / "en-us" / "cmudict-en-us.dict"
    if not path.is_file():
        raise AudioError(f"{path}: pocketsphinx's CMUdict is missing")
    return path


def _keys(phones: tuple[str, ...]) -> Iterator[tuple[str, ...]]:
    """One phoneme replaced by a wildcard, and a gap between two phonemes (or at either end):
    two pronunciations one substitution apart share a wildcard key; one phoneme added or
    dropped, a gap key of the shorter with a wildcard key of the longer (``+`` both)."""
    for i in range(len(phones)):
        yield (*phones[:i], "+", *phones[i + 1 :])
    for i in range(len(phones) + 1):
        yield (*phones[:i], "+", *phones[i:])


class SoundAlikes:
    """Which words of a vocabulary are one phoneme away from a word (CMUdict)."""

    def __init__(self, keep: Callable[[str], bool] | None = None, path: Path | None = None):
        self.keep = keep
        """Which dictionary words may be returned (None: all; the index then holds 134k)."""
        self.path = path
        self._pron: dict[str, tuple[str, ...]] = {}
        self._index: dict[tuple[str, ...], set[str]] = {}

    def setup(self) -> None:
        """Read the dictionary and index the kept words (once)."""
        if self._pron:
            return
        path = self.path or cmudict_path()
        every: dict[str, tuple[str, ...]] = {}
        with path.open(encoding="utf-8", errors="replace") as lines:
            for line in lines:
                word, *rest = line.split()
                if word.isalpha() and rest:  # "pen(2)": a second pronunciation, skipped
                    every.setdefault(word, tuple(rest))
        for word, phones in every.items():
            if self.keep is None or self.keep(word):
                for key in _keys(phones):
                    self._index.setdefault(key, set()).add(word)
        self._pron = every

    def near(self, word: str) -> list[str]:
        """The kept words one phoneme from ``word`` (sorted; none when CMUdict lacks it)."""
        self.setup()
        phones = self._pron.get(word.lower())
        if phones is None:
            return []
        out: set[str] = set()
        for key in _keys(phones):
            out |= self._index.get(key, set())
        out.discard(word.lower())
        return sorted(out)
