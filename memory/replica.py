"""A fleet replica kept on the robot's disk, so that a robot can start while the server is away.

:class:`~memory.postgres.PostgresMemory` answers every recognition from a replica in RAM. This
module writes that replica to a local file (when the memory opens, when the server comes back,
when it closes) and reads it back when the server cannot be reached at start: the robot then
recognises what the fleet knew at the last save, refuses to learn ("cannot learn right now"),
and catches up from the saved event cursor once the server answers.

The file is one ``.npz`` archive: a JSON header (format, server URL without password, the
server memory's creation stamp, learner, descriptor, cursor, labels) and one byte array per
state, encoded as the memory's own rows are (:func:`memory.persistence.encode_state`). It is
written to a temporary file beside the target, fsynced, then renamed over it, so a crash
leaves the old snapshot or the new one, never half of one. No pickles are read.
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from memory.base import ObjectLearner
from memory.learners import make_learner
from memory.persistence import MemoryStoreError, decode_state, encode_state

__all__ = ["FORMAT", "Replica", "load_replica", "save_replica"]

#: The header's ``format``: a file of another format is refused, not guessed at.
FORMAT = "teachbot-replica/1"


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
    """Write the replica atomically (temporary file, fsync, rename)."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    labels = sorted(learner.labels())
    header = {
        "format": FORMAT,
        "url": url,
        "created": created,
        "learner": learner_name,
        "params": learner.params(),
        "descriptor": descriptor,
        "cursor": cursor,
        "labels": labels,
    }
    arrays: dict[str, np.ndarray] = {
        "header": np.frombuffer(json.dumps(header).encode("utf-8"), dtype=np.uint8),
        "global": np.frombuffer(encode_state(learner.global_state()), dtype=np.uint8),
    }
    for i, label in enumerate(labels):
        arrays[f"l{i}"] = np.frombuffer(encode_state(learner.label_state(label)), dtype=np.uint8)
    fd, tmp = tempfile.mkstemp(prefix=target.name + ".", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            np.savez(f, **arrays)  # type: ignore[arg-type]
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def load_replica(path: str | os.PathLike[str], url: str) -> Replica:
    """The replica saved at ``path`` for the server memory ``url``; MemoryStoreError for a
    file that is not one, or one of another server's memory."""
    source = Path(path)
    try:
        with np.load(source, allow_pickle=False) as data:
            header = json.loads(bytes(data["header"]).decode("utf-8"))
            if header.get("format") != FORMAT:
                raise MemoryStoreError(f"{source}: not a teachbot replica")
            if header["url"] != url:
                raise MemoryStoreError(f"{source}: a replica of {header['url']}, not of {url}")
            learner = make_learner(header["learner"], **header["params"])
            learner.set_global_state(decode_state(bytes(data["global"])))
            for i, label in enumerate(header["labels"]):
                learner.set_label_state(label, decode_state(bytes(data[f"l{i}"])))
    except MemoryStoreError:
        raise
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise MemoryStoreError(f"{source}: unreadable replica ({exc})") from None
    return Replica(
        url=header["url"],
        created=str(header["created"]),
        learner=learner,
        learner_name=str(header["learner"]),
        descriptor=header["descriptor"],
        cursor=int(header["cursor"]),
    )
