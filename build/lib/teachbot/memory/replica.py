"""A fleet replica kept on the robot's disk, so that a robot can start while the server is away.

:class:`~teachbot.memory.postgres.PostgresMemory` answers every recognition from a replica in RAM.
This
module writes that replica to a local file (when the memory opens, when the server comes back,
when it closes) and reads it back when the server cannot be reached at start: the robot then
recognises what the fleet knew at the last save, refuses to learn ("cannot learn right now"),
and catches up from the saved event cursor once the server answers.

The file is the learner's own portable file (``ObjectLearner.save``, what ``teachbot memory
export`` writes: an npz archive, no pickle, written beside the target and renamed, so a crash
leaves the old snapshot or the new one), its meta carrying a ``replica`` record: the server URL
without password, the server memory's creation stamp, the learner's registry name, the
descriptor and the event cursor.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from teachbot.memory.base import MemoryInputError, ObjectLearner
from teachbot.memory.learners import load_learner_and_meta
from teachbot.memory.persistence import MemoryStoreError

__all__ = ["Replica", "load_replica", "save_replica"]


@dataclass(frozen=True)
class Replica:
    """A replica as saved."""

    url: str
    """The server memory it copies (without password)."""
    created: str
    """The server memory's creation stamp: a memory made anew there is another memory."""
    learner: ObjectLearner
    """The learner, every object in it."""
    learner_name: str
    """Its registry name."""
    descriptor: str | None
    """The descriptor its vectors come from."""
    cursor: int
    """The newest server event the replica reflects: catching up starts after it."""


def save_replica(
    path: str | os.PathLike[str],
    url: str,
    created: str,
    learner: ObjectLearner,
    learner_name: str,
    descriptor: str | None,
    cursor: int,
) -> None:
    """Write the replica atomically (the learner's portable file, with the replica record)."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    record = {"url": url, "created": created, "learner": learner_name, "descriptor": descriptor,
              "cursor": cursor}  # fmt: skip
    learner.save(target, extra={"replica": record})


def load_replica(path: str | os.PathLike[str], url: str) -> Replica:
    """The replica saved at ``path`` for the server memory ``url``; MemoryStoreError for a
    file that is not one, or one of another server's memory."""
    source = Path(path)
    try:
        learner, meta = load_learner_and_meta(source)
    except MemoryInputError as exc:
        raise MemoryStoreError(f"{source}: unreadable replica ({exc})") from None
    record = meta.get("replica")
    if not isinstance(record, dict):
        raise MemoryStoreError(f"{source}: not a teachbot replica")
    if record.get("url") != url:
        raise MemoryStoreError(f"{source}: a replica of {record.get('url')}, not of {url}")
    try:
        return Replica(
            url=url,
            created=str(record["created"]),
            learner=learner,
            learner_name=str(record["learner"]),  # the registry's name, as the server has it
            descriptor=record["descriptor"],
            cursor=int(record["cursor"]),
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise MemoryStoreError(f"{source}: unreadable replica ({exc})") from None
