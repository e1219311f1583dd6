"""teachbot's bottom module: the one error base, the version and the logger root.

Every error that bad input can cause (a bad file, a bad config value, an unknown label, a
missing device) derives from :class:`TeachbotError`, so a caller catches one class and the CLI
turns exactly these into exit status 2 with one line. Programming errors (using an Agent before
``setup()``) are ordinary ``RuntimeError`` s and keep their traceback.

It lives here, below every room (``teachbot.agent``, ``teachbot.dialogue``,
``teachbot.perception``, ``teachbot.memory``), so any room may import it and none imports another
room for it (cf. py_trees' ``common``). It imports nothing of teachbot's.
Each subclass also keeps the built-in base it had (``ValueError``, ``RuntimeError``), so code
that caught those still works.
"""

from __future__ import annotations

import logging
from importlib.metadata import PackageNotFoundError, version

__all__ = ["LOGGER_ROOT", "TeachbotError", "__version__"]

#: Every module logs under this root (``logging.getLogger(__name__)`` in ``teachbot.*``).
LOGGER_ROOT = "teachbot"

try:
    __version__ = version("teachbot")
except PackageNotFoundError:  # pragma: no cover - a source tree that was never installed
    __version__ = "0.0.0"

logging.getLogger(LOGGER_ROOT).addHandler(logging.NullHandler())


class TeachbotError(Exception):
    """Base of every error bad input can cause in teachbot (cf. hassil's ``HassilError``)."""
