"""The one error base of teachbot.

Every error that bad input can cause (a bad file, a bad config value, an unknown label, a
missing device) derives from :class:`TeachbotError`, so a caller catches one class and the CLI
turns exactly these into exit status 2 with one line. Programming errors (using an Agent before
``setup()``) are ordinary ``RuntimeError`` s and keep their traceback.

It lives in :mod:`memory` because memory is the bottom room: every other room may import it.
Each subclass also keeps the built-in base it had (``ValueError``, ``RuntimeError``), so code
that caught those still works.
"""

from __future__ import annotations

__all__ = ["TeachbotError"]


class TeachbotError(Exception):
    """Base of every error bad input can cause in teachbot (cf. hassil's ``HassilError``)."""
