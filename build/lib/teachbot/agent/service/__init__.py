"""teachbot as a service for a robot's software: HTTP + WebSocket with a live view
(:mod:`teachbot.agent.service.http`) and the Wyoming voice protocol
(:mod:`teachbot.agent.service.wyoming`).

Both drive one :class:`~teachbot.agent.service.shared.SharedAgent`. Importing this package is light;
fastapi, uvicorn and wyoming load only in the modules that serve.
"""

from __future__ import annotations

from teachbot.agent.service.inputs import BadRequest, NotFound, ServiceError
from teachbot.agent.service.shared import SharedAgent

__all__ = ["BadRequest", "NotFound", "ServiceError", "SharedAgent"]
