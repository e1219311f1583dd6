"""The session log: one JSON object per line for every event and what the agent decided.

A log is enough to replay a session (:func:`read_events` gives the events back, with each
view's source so the images can be read again) and to debug one (every parse, fusion mode,
state change, recognition and memory change is there). Lines are flushed as they are written,
so a crash loses at most the line being written.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import asdict
from pathlib import Path
from typing import TYPE_CHECKING, Any, TextIO

from teachbot.common import TeachbotError
from teachbot.memory.store import is_database_file
from teachbot.perception.events import Interaction, Utterance

if TYPE_CHECKING:
    from teachbot.agent.config import TeachbotConfig

__all__ = ["LOG_VERSION", "SessionLog", "SessionLogError", "read_events", "read_log"]

LOG_VERSION = 1


class SessionLogError(TeachbotError, ValueError):
    """A log line that cannot be read; the message names the file and line."""


class SessionLog:
    """Appends records to a JSON-lines file."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if is_database_file(self.path):
            raise SessionLogError(
                f"{self.path}: that is a database file (a memory?); write the log elsewhere"
            )
        self._file: TextIO | None = self.path.open("a", encoding="utf-8")

    def _put(self, record: dict[str, Any]) -> None:
        if self._file is None:
            return
        self._file.write(json.dumps(record, ensure_ascii=False, default=_jsonable) + "\n")
        self._file.flush()

    def write_header(self, config: TeachbotConfig, memory_path: Path | None) -> None:
        from teachbot.memory.pg_connection import redact  # a server URL's password stays out

        settings = asdict(config)
        if settings["memory"]["path"] is not None:
            settings["memory"]["path"] = redact(settings["memory"]["path"])
        self._put(
            {
                "type": "session",
                "version": LOG_VERSION,
                "wall_time": time.time(),
                "memory": redact(str(memory_path)) if memory_path is not None else None,
                "config": settings,
            }
        )

    def write_turn(self, event: Utterance | Interaction | None, turn: dict[str, Any]) -> None:
        """One event and what it did: ``turn`` is the turn's wire form
        (:meth:`~teachbot.agent.core.TurnResult.to_dict`)."""
        record: dict[str, Any] = {"type": turn["event"], **turn}
        if isinstance(event, Utterance):
            record["utterance"] = event.to_dict()
        elif isinstance(event, Interaction):
            record["interaction"] = event.to_dict()
        self._put(record)

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None


def _jsonable(value: Any) -> Any:
    if hasattr(value, "tolist"):
        return value.tolist()
    if isinstance(value, Path):
        return str(value)
    return str(value)


def read_log(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """Every record of a log; a damaged line is an error naming its line."""
    records = []
    with Path(path).open(encoding="utf-8") as handle:
        for number, line in enumerate(handle, 1):
            if not line.strip():
                continue
            try:
                record = json.loads(line)
            except json.JSONDecodeError as exc:
                raise SessionLogError(f"{path}:{number}: not a JSON line ({exc.msg})") from None
            if not isinstance(record, dict) or "type" not in record:
                raise SessionLogError(f"{path}:{number}: not a session log record")
            records.append(record)
    return records


def read_events(path: str | os.PathLike[str]) -> list[Utterance | Interaction | float]:
    """The events of a log, in order, ready to feed to a fresh agent: utterances,
    interactions (views by source, to be read again) and tick times."""
    events: list[Utterance | Interaction | float] = []
    for record in read_log(path):
        try:
            if record["type"] == "utterance":
                events.append(Utterance.from_dict(record["utterance"]))
            elif record["type"] == "interaction":
                events.append(Interaction.from_dict(record["interaction"]))
            elif record["type"] == "tick":
                events.append(float(record["time"]))
        except (KeyError, TypeError, ValueError) as exc:
            raise SessionLogError(f"{path}: bad {record['type']} record ({exc})") from None
    return events
