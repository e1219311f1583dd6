"""Reply templates from a data file, varied but deterministic under a seed."""

from __future__ import annotations

import random
import string
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from teachbot.common import TeachbotError

__all__ = ["Replies", "Reply", "ReplyError", "with_article"]


_PLACEHOLDERS = {"label", "a_label", "old", "new", "guess", "a_guess", "labels", "count", "problem"}


class ReplyError(TeachbotError, ValueError):
    """A reply file that cannot be used, or a reply key it lacks."""


@dataclass(frozen=True)
class Reply:
    """One thing the robot says."""

    key: str
    """The situation (``answer``, ``learned_new``, ...): stable for tests and logs."""
    text: str
    """The sentence, filled in."""

    def to_dict(self) -> dict[str, str]:
        """The wire form: ``{"key", "text"}``."""
        return {"key": self.key, "text": self.text}


class Replies:
    """Chooses and fills reply templates; the same seed gives the same choices."""

    def __init__(self, language: str = "en", path: str | Path | None = None, seed: int = 0):
        self.language = language
        self.path = Path(path) if path is not None else None
        self.seed = seed
        self._templates: dict[str, list[str]] = {}
        self._rng = random.Random(seed)

    def setup(self) -> None:
        from teachbot.dialogue.datafiles import read_mapping

        source, data = read_mapping("replies", self.language, self.path, ReplyError)
        for key, variants in data.items():
            if not (
                isinstance(variants, list)
                and variants
                and all(isinstance(v, str) for v in variants)
            ):
                raise ReplyError(f"{source}: {key!r} must be a non-empty list of texts")
            for variant in variants:
                for _, field_name, _, _ in string.Formatter().parse(variant):
                    if field_name is not None and field_name not in _PLACEHOLDERS:
                        raise ReplyError(f"{source}: {key!r}: unknown placeholder {field_name!r}")
        self._templates = {str(k): list(v) for k, v in data.items()}

    def reset(self, seed: int | None = None) -> None:
        """Start the choices over (a replayed session says the same words)."""
        if seed is not None:
            self.seed = seed
        self._rng = random.Random(self.seed)

    def say(self, key: str, **values: Any) -> Reply:
        variants = self._templates.get(key)
        if not variants:
            raise ReplyError(f"no reply template {key!r}")
        template = variants[self._rng.randrange(len(variants))]
        text = template.format_map(_Blank(values))
        return Reply(key, text[:1].upper() + text[1:])

    @property
    def keys(self) -> list[str]:
        return sorted(self._templates)


class _Blank(dict[str, Any]):
    def __missing__(self, key: str) -> str:
        return ""


def with_article(label: str) -> str:
    """ "an apple", "a pear", "glasses" (a plural takes none)."""
    if label.endswith("s") and not label.endswith("ss"):
        return label
    return ("an " if label[:1] in "aeiou" else "a ") + label
