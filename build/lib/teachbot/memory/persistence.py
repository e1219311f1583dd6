"""What the SQLite and the PostgreSQL memory share: the write rules, once.

A persistent memory is a learner plus a change log. Every change (learn, forget, relabel,
rollback, import) runs inside one backend transaction that first brings the in-memory learner
up to the newest committed change (so a write never builds on a stale copy), then applies
the change to the learner, writes the labels it touched, the global state and one event row,
and commits. If anything fails before the commit returns, the learner is put back exactly as
it was: the memory in RAM never holds a change the database does not.

The change log's sequence number is the memory's version: the learner in RAM always says
which event it reflects (``cursor``), read in the same transaction as the data it loaded.
"""

from __future__ import annotations

import copy
import json
import math
import os
import time
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from teachbot.common import TeachbotError
from teachbot.memory.base import (
    LabelError,
    LearnerStats,
    MemoryInputError,
    ObjectLearner,
    Recognition,
    State,
    check_label,
    check_vector,
    pack_state,
    read_portable,
    unpack_state,
)
from teachbot.memory.learners import make_learner

__all__ = [
    "SCHEMA_VERSION",
    "Checkpoint",
    "MemoryEvent",
    "MemoryStoreError",
    "MemoryUnavailableError",
    "PersistentMemory",
    "check_params",
    "decode_state",
    "encode_state",
]

SCHEMA_VERSION = 1


class MemoryStoreError(MemoryInputError):
    """The memory cannot be used as asked; it is left as it was."""


class MemoryUnavailableError(TeachbotError, ConnectionError):
    """The shared memory's server cannot be reached: nothing was learned or changed.

    Recognition goes on from the local replica; the change can be tried again later."""


@dataclass(frozen=True)
class MemoryEvent:
    """One committed change, as the audit trail keeps it."""

    seq: int
    """Commit number, increasing."""
    time: float
    """Unix time of the commit."""
    op: str
    """learn, forget, relabel, rollback or import."""
    label: str | None
    """The label it touched (relabel: the new name)."""
    detail: dict[str, Any]
    """Op-specific facts: vectors kept after a learn, the old name of a relabel, ..."""


@dataclass(frozen=True, eq=False)
class Checkpoint:
    """One label's state before a teach, so the teach can be taken back."""

    label: str
    """The label about to be taught."""
    label_state: dict[str, np.ndarray] | None
    """Its stored state then (None: the label did not exist)."""
    global_state: dict[str, np.ndarray]
    """The learner's shared state then (counts, calibration, covariance)."""
    last_seq: int
    """The event the memory reflected then; a rollback is refused if anything but this
    memory's own learns of ``label`` followed."""


def _copy_state(state: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
    return {key: np.array(value, copy=True) for key, value in state.items()}


def check_params(params: Mapping[str, Any]) -> str:
    """The learner's settings as JSON; a NaN or infinite number is refused (it would be
    stored for good and printed as ``NaN``, which is not JSON)."""
    for key, value in params.items():
        if isinstance(value, float) and not math.isfinite(value):
            raise MemoryStoreError(f"learner setting {key}={value} is not a finite number")
    return json.dumps(dict(params), allow_nan=False)


class Transaction(Protocol):
    """The writes a backend offers inside one transaction."""

    def put_label(self, label: str, state: bytes, n_vectors: int) -> None: ...

    def delete_label(self, label: str) -> None: ...

    def delete_all_labels(self) -> None: ...

    def put_global(self, state: bytes) -> None: ...

    def put_meta(self, key: str, value: str) -> None: ...

    def event(self, op: str, label: str | None, detail: dict[str, Any]) -> int: ...

    def events_after(self, seq: int) -> list[tuple[int, str, str | None]]: ...


@dataclass
class _Saved:
    """The learner as it was before a change, to put back if the change fails."""

    learner: ObjectLearner | None  # a whole copy (import), else None
    labels: dict[str, State | None]
    global_state: State
    learner_name: str
    descriptor: str | None


class PersistentMemory:
    """A learner whose every change is one transaction of a backend; the learner's API."""

    learner: ObjectLearner
    learner_name: str
    descriptor: str | None
    read_only: bool

    def __init__(
        self,
        learner: ObjectLearner,
        learner_name: str,
        descriptor: str | None,
        read_only: bool,
        cursor: int,
    ) -> None:
        self.learner = learner
        self.learner_name = learner_name
        self.descriptor = descriptor
        self.read_only = read_only
        self.cursor = cursor
        """The newest event the learner in RAM reflects."""
        self._mine: set[int] = set()  # events this object committed: rollback undoes only those
        self._pending: int | None = None  # the event of the change in progress

    # -- what a backend provides --------------------------------------------------------

    @property
    def location(self) -> str:
        """The file or server URL, for messages."""
        raise NotImplementedError

    @contextmanager
    def _begin(self) -> Iterator[Transaction]:
        """One write transaction, holding the memory's write lock, the learner already
        brought up to the newest commit; commits on a clean exit."""
        raise NotImplementedError
        yield  # pragma: no cover

    def _refresh(self) -> None:
        """Follow changes committed elsewhere (reads call this; may do nothing)."""

    def events(self, label: str | None = None, limit: int | None = None) -> list[MemoryEvent]:
        raise NotImplementedError

    def integrity_check(self) -> str:
        raise NotImplementedError

    def close(self) -> None:
        raise NotImplementedError

    # -- the write path -----------------------------------------------------------------

    def _check(
        self, where: object, learner: str | None, descriptor: str | None, dim: int | None
    ) -> None:
        """Refuse a memory that is not the one asked for (None: anything goes); ``where``
        names it (its file, or its URL without a password)."""
        if learner is not None and learner != self.learner_name:
            raise MemoryStoreError(
                f"{where}: holds a {self.learner_name!r} memory, not {learner!r}"
            )
        if descriptor is not None and self.descriptor not in (None, descriptor):
            raise MemoryStoreError(
                f"{where}: made with descriptor {self.descriptor!r}, not {descriptor!r}"
            )
        if dim is not None and self.learner.dim not in (None, dim):
            raise MemoryStoreError(
                f"{where}: holds vectors of length {self.learner.dim}, not {dim}"
            )

    def _writable(self) -> None:
        if self.read_only:
            raise MemoryStoreError(f"{self.location}: opened read-only")

    def _save(self, touched: Sequence[str] | None) -> _Saved:
        labels: dict[str, State | None] = {}
        for label in touched or ():
            try:
                labels[label] = _copy_state(self.learner.label_state(label))
            except LabelError:  # not known yet
                labels[label] = None
        return _Saved(
            learner=copy.deepcopy(self.learner) if touched is None else None,
            labels=labels,
            global_state=_copy_state(self.learner.global_state()),
            learner_name=self.learner_name,
            descriptor=self.descriptor,
        )

    def _restore(self, saved: _Saved) -> None:
        if saved.learner is not None:
            self.learner = saved.learner
        for label, state in saved.labels.items():
            if state is None:
                if label in self.learner.labels():
                    self.learner.forget(label)
            else:
                self.learner.set_label_state(label, state)
        self.learner.set_global_state(saved.global_state)
        self.learner_name, self.descriptor = saved.learner_name, saved.descriptor

    @contextmanager
    def _change(self, touched: Sequence[str] | None) -> Iterator[Transaction]:
        """A change of the ``touched`` labels (None: possibly all) in one transaction; the
        learner is put back if it does not commit."""
        self._writable()
        saved: _Saved | None = None
        self._pending = None
        try:
            with self._begin() as tx:
                saved = self._save(touched)
                yield tx
        except BaseException:
            if saved is not None:
                self._restore(saved)
            raise
        if self._pending is not None:
            self._mine.add(self._pending)
            self.cursor = self._pending

    #: How the backend stores a state (npz for SQLite, raw arrays for PostgreSQL).
    _pack = staticmethod(pack_state)

    def _write_label(self, tx: Transaction, label: str) -> None:
        tx.put_label(
            label,
            self._pack(self.learner.label_state(label)),
            self.learner.stats().per_label[label],
        )

    def _write_global(self, tx: Transaction) -> None:
        tx.put_global(self._pack(self.learner.global_state()))

    def _event(self, tx: Transaction, op: str, label: str | None, **detail: Any) -> int:
        self._pending = tx.event(op, label, detail)
        return self._pending

    # -- the learner's API, persisted ---------------------------------------------------

    @property
    def dim(self) -> int | None:
        return self.learner.dim

    def learn_one(self, x: np.ndarray, label: str) -> int:
        """Learn one view and commit it; returns the event's sequence number."""
        self._writable()
        label = check_label(label)
        check_vector(x, self.learner.dim)
        with self._change([label]) as tx:
            vector = check_vector(x, self.learner.dim)  # the dim may have come with a catch-up
            self.learner.learn_one(vector, label)
            self._write_label(tx, label)
            self._write_global(tx)
            return self._event(tx, "learn", label, n_vectors=self.learner.stats().per_label[label])

    def _known(self, label: str) -> None:
        if label not in self.learner.labels():
            known = ", ".join(self.learner.labels()[:10]) or "nothing yet"
            raise LabelError(f"unknown label {label!r} (known: {known})")

    def forget(self, label: str) -> int:
        label = check_label(label)
        self._writable()
        self._refresh()
        self._known(label)
        with self._change([label]) as tx:
            self._known(label)
            self.learner.forget(label)
            tx.delete_label(label)
            self._write_global(tx)
            return self._event(tx, "forget", label)

    def relabel(self, old: str, new: str) -> int:
        old, new = check_label(old), check_label(new)
        self._writable()
        self._refresh()
        self._known(old)
        with self._change([old, new]) as tx:
            self._known(old)
            self.learner.relabel(old, new)
            if old != new:
                tx.delete_label(old)
                self._write_label(tx, new)
            self._write_global(tx)
            return self._event(tx, "relabel", new, old=old)

    def checkpoint(self, label: str) -> Checkpoint:
        """Remember ``label``'s state now, so that the learns that follow can be taken back
        ("no, it's a pear" right after "this is an apple")."""
        label = check_label(label)
        self._writable()
        self._refresh()
        known = label in self.learner.labels()
        return Checkpoint(
            label=label,
            label_state=_copy_state(self.learner.label_state(label)) if known else None,
            global_state=_copy_state(self.learner.global_state()),
            last_seq=self.cursor,
        )

    def rollback(self, checkpoint: Checkpoint) -> int:
        """Undo this memory's learns of ``checkpoint.label`` since the checkpoint.

        Refused (MemoryStoreError, nothing changed) if anything else happened to the memory
        since, here or in another process or robot: then the caller learns on top instead.
        """
        with self._change([checkpoint.label]) as tx:
            later = tx.events_after(checkpoint.last_seq)
            if not later or any(
                op != "learn" or lab != checkpoint.label or seq not in self._mine
                for seq, op, lab in later
            ):
                raise MemoryStoreError(
                    f"{self.location}: cannot take back {checkpoint.label!r}: the memory "
                    "changed in between"
                )
            if checkpoint.label_state is None:
                self.learner.forget(checkpoint.label)
                tx.delete_label(checkpoint.label)
            else:
                self.learner.set_label_state(checkpoint.label, checkpoint.label_state)
                self._write_label(tx, checkpoint.label)
            self.learner.set_global_state(checkpoint.global_state)
            self._write_global(tx)
            return self._event(tx, "rollback", checkpoint.label, undone=len(later))

    def predict_one(self, x: np.ndarray) -> str | None:
        self._refresh()
        return self.learner.predict_one(x)

    def predict_proba_one(self, x: np.ndarray) -> dict[str, float]:
        self._refresh()
        return self.learner.predict_proba_one(x)

    def recognize(self, x: np.ndarray) -> Recognition:
        self._refresh()
        return self.learner.recognize(x)

    def labels(self) -> list[str]:
        self._refresh()
        return self.learner.labels()

    def stats(self) -> LearnerStats:
        self._refresh()
        return self.learner.stats()

    # -- portable files -----------------------------------------------------------------

    def export(self, path: str | os.PathLike[str]) -> None:
        """Write the whole memory to one portable file (``ObjectLearner.save`` format)."""
        self._refresh()
        self.learner.save(path, extra={"descriptor": self.descriptor})

    def check_import(
        self, path: str | os.PathLike[str], replace: bool = False
    ) -> tuple[dict[str, Any], State, list[State]]:
        """Everything ``import_`` checks, without writing: the file's meta, global and label
        states, labels cleaned exactly as ``learn`` cleans them."""
        meta, global_state, states = read_portable(path)
        descriptor = meta.get("descriptor")
        if descriptor and self.descriptor and descriptor != self.descriptor and not replace:
            raise MemoryStoreError(
                f"{path}: made with descriptor {descriptor!r}, this memory uses {self.descriptor!r}"
            )
        try:
            labels = [check_label(label) for label in meta["labels"]]
        except MemoryInputError as exc:
            raise MemoryStoreError(f"{path}: {exc}") from None
        doubled = sorted({label for label in labels if labels.count(label) > 1})
        if doubled:
            raise MemoryStoreError(
                f"{path}: names one object more than once: {', '.join(doubled[:10])}"
            )
        meta = {**meta, "labels": labels}
        file_dim = int(global_state["dim"])
        if (
            not replace
            and file_dim >= 0
            and self.learner.dim is not None
            and file_dim != self.learner.dim
        ):
            raise MemoryStoreError(
                f"{path}: vectors of length {file_dim}, this memory holds {self.learner.dim}"
            )
        try:
            incoming = make_learner(meta["learner"], **meta["params"])
            check_params(incoming.params())
        except (ValueError, TypeError) as exc:
            raise MemoryStoreError(f"{path}: unusable learner settings ({exc})") from None
        if not replace:
            if incoming.name != self.learner.name:
                raise MemoryStoreError(
                    f"{path}: holds a {meta['learner']!r} memory; this one is "
                    f"{self.learner.name!r} (use --replace)"
                )
            mine = self.learner.params()
            differ = sorted(k for k in mine if incoming.params().get(k) != mine[k])
            if differ:
                raise MemoryStoreError(
                    f"{path}: made with other settings ({', '.join(differ)}) (use --replace)"
                )
            conflicts = sorted(set(labels) & set(self.labels()))
            if conflicts:
                raise MemoryStoreError(
                    f"{path}: already known here: {', '.join(conflicts[:10])} (use --replace)"
                )
        return meta, global_state, states

    def import_(self, path: str | os.PathLike[str], replace: bool = False) -> list[str]:
        """Add the objects of an export file; ``replace`` makes this memory the file's.

        Without ``replace`` the file must hold the same learner with the same settings, and
        labels already known here are a conflict: nothing changes. An empty memory takes
        the file's global state (covariance, calibration); a non-empty one merges it.
        With ``replace`` the memory takes the file's learner and settings too.
        """
        self._writable()
        self._refresh()
        meta, global_state, states = self.check_import(path, replace)
        labels: list[str] = meta["labels"]
        descriptor = meta.get("descriptor")
        with self._change(None) as tx:
            if not replace:  # a catch-up may have brought the same names in meanwhile
                conflicts = sorted(set(labels) & set(self.learner.labels()))
                if conflicts:
                    raise MemoryStoreError(f"{path}: already known here: {conflicts[0]}")
            if replace or not self.learner.labels():
                if replace:
                    self.learner = make_learner(meta["learner"], **meta["params"])
                    self.learner_name = str(meta["learner"])
                    tx.delete_all_labels()
                    tx.put_meta("learner", self.learner_name)
                    tx.put_meta("params", check_params(self.learner.params()))
                self.learner.set_global_state(global_state)
            else:
                self.learner.merge_global_state(global_state)
            for label, state in zip(labels, states, strict=True):
                self.learner.set_label_state(label, state)
                self._write_label(tx, label)
            self._write_global(tx)
            if descriptor and (replace or not self.descriptor):
                tx.put_meta("descriptor", descriptor)
                self.descriptor = descriptor
            self._event(tx, "import", None, file=str(path), labels=labels, replace=replace)
        return labels

    def copy_into(self, other: PersistentMemory, history: bool = True) -> int:
        """Put this memory's objects into the empty memory ``other`` (``memory copy``), and
        with ``history`` its audit trail before them (each event as it was, its original
        number, time and memory under ``detail["copied"]``), all in one transaction; returns
        the number of objects."""
        self._refresh()
        trail = self.events() if history else []
        if other.learner.labels():
            raise MemoryStoreError(f"{other.location}: not empty; copy only into a new memory")
        with other._change(None) as tx:
            other.learner = copy.deepcopy(self.learner)
            other.learner_name = self.learner_name
            other.descriptor = self.descriptor
            tx.delete_all_labels()
            tx.put_meta("learner", self.learner_name)
            tx.put_meta("params", check_params(self.learner.params()))
            tx.put_meta("descriptor", self.descriptor or "")
            for label in other.learner.labels():
                other._write_label(tx, label)
            other._write_global(tx)
            for past in trail:
                origin = {"seq": past.seq, "time": past.time, "from": self.location}
                tx.event(past.op, past.label, {**past.detail, "copied": origin})
            other._event(
                tx, "import", None, file=self.location, labels=other.learner.labels(), replace=True
            )
        return len(other.learner.labels())

    def __enter__(self) -> PersistentMemory:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


_RAW = b"TBS1"


def encode_state(state: Mapping[str, np.ndarray]) -> bytes:
    """A learner state as raw arrays behind a small JSON header (the PostgreSQL rows).

    Decoding is one buffer view per array: a fresh replica of 1,000 objects loads without
    unzipping 5,000 npz members (the SQLite file keeps npz, its schema's format)."""
    header, chunks = [], []
    for key, value in state.items():
        array = np.asarray(value)  # tobytes() is C order; ascontiguousarray would make 0-d 1-d
        if array.dtype.hasobject:
            raise TypeError(f"state {key!r} holds Python objects")
        header.append([key, array.dtype.str, list(array.shape)])
        chunks.append(array.tobytes())
    head = json.dumps(header).encode()
    return b"".join([_RAW, len(head).to_bytes(4, "little"), head, *chunks])


def decode_state(blob: bytes) -> State:
    """The state ``encode_state`` wrote (npz blobs are read too)."""
    if not blob.startswith(_RAW):
        return unpack_state(blob)
    size = int.from_bytes(blob[4:8], "little")
    header = json.loads(blob[8 : 8 + size])
    buffer = bytearray(blob[8 + size :])  # one writable copy for all the arrays
    state: State = {}
    offset = 0
    for key, dtype, shape in header:
        kind = np.dtype(dtype)
        count = int(np.prod(shape, dtype=np.int64))
        state[key] = np.frombuffer(buffer, kind, count, offset).reshape(tuple(shape))
        offset += count * kind.itemsize
    return state


def new_meta(learner: ObjectLearner, learner_name: str, descriptor: str | None) -> dict[str, str]:
    """The meta rows of a new memory."""
    return {
        "schema_version": str(SCHEMA_VERSION),
        "learner": learner_name,
        "params": check_params(learner.params()),
        "descriptor": descriptor or "",
        "created": str(time.time()),
    }


def default_memory_path() -> Path:
    """``$XDG_DATA_HOME/teachbot/memory.sqlite`` (``~/.local/share`` by default)."""
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "teachbot" / "memory.sqlite"
