"""teachbot: teach a robot new objects by pointing, showing and speaking.

The one public face for code that embeds teachbot (``docs/embedding.md``). Everything not
named in ``__all__`` here is internal and may move between releases::

    import teachbot

    with teachbot.Agent(teachbot.load_config("teachbot.yaml")).setup() as agent:
        agent.see(teachbot.Interaction(teachbot.InteractionKind.SHOW, time=0.0,
                                       views=(teachbot.ObjectView("mug.png", image=rgb),)))
        print(agent.hear(teachbot.Utterance("this is a mug", start=0.2, end=1.0)).text)
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

from agent.config import TeachbotConfig, load_config
from agent.core import Agent, AgentError, TurnResult, open_memory
from agent.session import Session, SessionSummary, SessionTurn
from memory.base import ObjectMemory, Recognition
from memory.errors import TeachbotError
from memory.store import MemoryStore
from perception.events import Interaction, InteractionKind, ObjectView, Utterance, Word
from perception.speech import read_audio

try:
    __version__ = version("teachbot")
except PackageNotFoundError:  # pragma: no cover - running from a source tree without install
    __version__ = "0.0.0"

__all__ = [
    "Agent",
    "AgentError",
    "Interaction",
    "InteractionKind",
    "MemoryStore",
    "ObjectMemory",
    "ObjectView",
    "Recognition",
    "Session",
    "SessionSummary",
    "SessionTurn",
    "TeachbotConfig",
    "TeachbotError",
    "TurnResult",
    "Utterance",
    "Word",
    "__version__",
    "load_config",
    "open_memory",
    "read_audio",
]

import logging as _logging

_logging.getLogger(__name__).addHandler(_logging.NullHandler())
