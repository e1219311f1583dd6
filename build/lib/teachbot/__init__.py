"""teachbot: teach a robot new objects by pointing, showing and speaking.

The one public face for code that embeds teachbot (``docs/embedding.md``). Everything not
named in ``__all__`` here is internal and may move between releases::

    import teachbot

    with teachbot.Agent(teachbot.load_config("teachbot.yaml")).setup() as agent:
        agent.see(teachbot.Interaction(teachbot.InteractionKind.SHOW, time=0.0,
                                       views=(teachbot.ObjectView("mug.png", image=rgb),)))
        print(agent.hear(teachbot.Utterance("this is a mug", start=0.2, end=1.0)).text)

The rooms are sub-packages (``teachbot.agent``, ``teachbot.dialogue``, ``teachbot.perception``,
``teachbot.memory``: folders at the repository root, linked in here), so installing teachbot
puts one name into site-packages. The names below are resolved on first use, so ``import
teachbot.memory`` does not pull in the agent and its engines.
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

from teachbot.common import TeachbotError, __version__

if TYPE_CHECKING:
    from teachbot.agent.config import TeachbotConfig, load_config
    from teachbot.agent.core import Agent, AgentError, TurnResult, open_memory
    from teachbot.agent.session import Session, SessionSummary, SessionTurn
    from teachbot.dialogue.conversation import Decision, MemoryChange
    from teachbot.dialogue.replies import Reply
    from teachbot.dialogue.understanding import Intent, Parse
    from teachbot.memory.base import ObjectMemory, Recognition
    from teachbot.memory.store import MemoryStore
    from teachbot.perception.events import (
        Interaction,
        InteractionKind,
        ObjectView,
        Utterance,
        Word,
    )
    from teachbot.perception.speech import read_audio

#: public name -> the module that defines it
_EXPORTS = {
    "Agent": "teachbot.agent.core",
    "AgentError": "teachbot.agent.core",
    "TurnResult": "teachbot.agent.core",
    "open_memory": "teachbot.agent.core",
    "TeachbotConfig": "teachbot.agent.config",
    "load_config": "teachbot.agent.config",
    "Session": "teachbot.agent.session",
    "SessionSummary": "teachbot.agent.session",
    "SessionTurn": "teachbot.agent.session",
    "Decision": "teachbot.dialogue.conversation",
    "MemoryChange": "teachbot.dialogue.conversation",
    "Reply": "teachbot.dialogue.replies",
    "Intent": "teachbot.dialogue.understanding",
    "Parse": "teachbot.dialogue.understanding",
    "ObjectMemory": "teachbot.memory.base",
    "Recognition": "teachbot.memory.base",
    "MemoryStore": "teachbot.memory.store",
    "Interaction": "teachbot.perception.events",
    "InteractionKind": "teachbot.perception.events",
    "ObjectView": "teachbot.perception.events",
    "Utterance": "teachbot.perception.events",
    "Word": "teachbot.perception.events",
    "read_audio": "teachbot.perception.speech",
}

__all__ = [
    "Agent",
    "AgentError",
    "Decision",
    "Intent",
    "Interaction",
    "InteractionKind",
    "MemoryChange",
    "MemoryStore",
    "ObjectMemory",
    "ObjectView",
    "Parse",
    "Recognition",
    "Reply",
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


def __getattr__(name: str) -> Any:
    """The public names, imported from their room when first asked for (PEP 562)."""
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'teachbot' has no attribute {name!r}")
    value = getattr(import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})
