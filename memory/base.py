"""What every object learner shares: the river-shaped API, input checks and portable state.

A learner keeps its state per label (so the SQLite store can write one label in one
transaction) plus a small global part (counters, random state, calibration samples).
"""

from __future__ import annotations

import io
import json
import math
import os
import threading
import unicodedata
import zipfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar, Protocol, runtime_checkable

import numpy as np

from teachbot.common import TeachbotError

__all__ = [
    "ARRAY_STATE",
    "FORMAT_VERSION",
    "LabelError",
    "LearnerStats",
    "MemoryInputError",
    "ObjectLearner",
    "ObjectMemory",
    "Recognition",
    "State",
    "check_label",
    "check_vector",
    "pack_state",
    "read_portable",
    "unpack_state",
]

#: One learner's state for one label, or its global part: named numpy arrays.
State = dict[str, np.ndarray]

#: Version of the portable export file (and of the per-label state layout inside it).
FORMAT_VERSION = 1

ARRAY_STATE = "state"


class MemoryInputError(TeachbotError, ValueError):
    """Bad input to an object memory; the memory is unchanged when this is raised."""


class LabelError(MemoryInputError, KeyError):
    """A label that the memory does not know (forget, relabel, show)."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0]) if self.args else ""


@dataclass(frozen=True)
class Recognition:
    """The memory's answer to "what is this?" for one view."""

    label: str | None
    """Best label by k-NN majority (closed set); None only when the memory is empty."""
    confidence: float
    """Share of the votes (or probability) that went to ``label``, in [0, 1]."""
    distance: float
    """Distance from the query to the nearest stored vector of ``label`` (inf if none)."""
    unknown: bool
    """True when the query is further from every stored vector than the open-set threshold,
    or the memory is empty: the dialogue should say "I don't know this one"."""
    threshold: float | None
    """The open-set threshold in force (None: not calibrated yet, nothing is rejected)."""
    neighbours: tuple[tuple[str, float], ...] = ()
    """The k nearest stored vectors as (label, distance), nearest first."""


@dataclass(frozen=True)
class LearnerStats:
    """Sizes a user or an evaluation reports."""

    n_labels: int
    """Number of known labels."""
    stored_vectors: int
    """Vectors kept in memory over all labels (centroids, views or means)."""
    max_vectors_per_class: int
    """The largest number of vectors any one label holds."""
    n_updates: int
    """learn_one calls since the memory was created."""
    per_label: dict[str, int] = field(default_factory=dict)
    """Vectors kept per label."""

    def as_dict(self) -> dict[str, Any]:
        return {
            "n_labels": self.n_labels,
            "stored_vectors": self.stored_vectors,
            "max_vectors_per_class": self.max_vectors_per_class,
            "n_updates": self.n_updates,
            "per_label": dict(self.per_label),
        }


@runtime_checkable
class ObjectMemory(Protocol):
    """The object memory as the dialogue and the evaluation see it."""

    name: str

    def learn_one(self, x: np.ndarray, label: str) -> None: ...

    def predict_one(self, x: np.ndarray) -> str | None: ...

    def predict_proba_one(self, x: np.ndarray) -> dict[str, float]: ...

    def recognize(self, x: np.ndarray) -> Recognition: ...

    def forget(self, label: str) -> None: ...

    def relabel(self, old: str, new: str) -> None: ...

    def labels(self) -> list[str]: ...

    def stats(self) -> LearnerStats: ...


def check_label(label: object) -> str:
    """Labels are the object's name as the person said it: a non-empty string of printable
    characters that can be stored (no lone surrogates, no control or zero-width characters:
    a label must read back the way it looks)."""
    if not isinstance(label, str):
        raise MemoryInputError(f"a label must be a string, got {type(label).__name__}")
    try:
        label.encode("utf-8")
    except UnicodeEncodeError:
        raise MemoryInputError("a label must be text (it holds an unpaired surrogate)") from None
    if any(
        unicodedata.category(ch) in ("Cc", "Cf", "Co", "Cs") and not ch.isspace() for ch in label
    ):
        raise MemoryInputError(
            "a label must hold only printable characters (no control or zero-width ones)"
        )
    cleaned = " ".join(label.split())
    if not cleaned:
        raise MemoryInputError("a label must not be empty")
    if len(cleaned) > 200:
        raise MemoryInputError(f"a label must be at most 200 characters, got {len(cleaned)}")
    return cleaned


def check_vector(x: object, dim: int | None) -> np.ndarray:
    """A float64 copy of one descriptor, so the caller's array is never touched."""
    try:
        arr = np.array(x, dtype=np.float64, copy=True)
    except (TypeError, ValueError) as exc:
        raise MemoryInputError(f"a descriptor must be a numeric vector: {exc}") from None
    if arr.ndim != 1:
        raise MemoryInputError(f"a descriptor must be 1-D, got shape {arr.shape}")
    if arr.size == 0:
        raise MemoryInputError("a descriptor must not be empty")
    if dim is not None and arr.size != dim:
        raise MemoryInputError(f"descriptor has length {arr.size}, this memory holds length {dim}")
    if not np.all(np.isfinite(arr)):
        raise MemoryInputError("descriptor has NaN or infinite values")
    return arr


def pack_state(state: Mapping[str, np.ndarray]) -> bytes:
    """Arrays to bytes (npz, no pickle) for SQLite blobs and export files."""
    buffer = io.BytesIO()
    arrays: dict[str, Any] = {key: np.asarray(value) for key, value in state.items()}
    np.savez(buffer, **arrays)
    return buffer.getvalue()


def unpack_state(blob: bytes) -> State:
    with np.load(io.BytesIO(blob), allow_pickle=False) as data:
        return {key: data[key] for key in data.files}


def _json_array(value: Any) -> np.ndarray:
    return np.array(json.dumps(value))


def _from_json_array(array: np.ndarray) -> Any:
    return json.loads(str(array))


class ObjectLearner:
    """Shared plumbing; subclasses implement the per-label state and the decision.

    Subclasses set ``name``, keep their hyper-parameters as constructor arguments listed in
    ``params()``, and implement ``_learn``, ``_forget``, ``_merge_labels``, ``_scores`` and
    the state methods.
    """

    name: ClassVar[str] = "learner"
    #: The most vectors one label may hold (None: unbounded).
    cap: int | None = None

    def __init__(self) -> None:
        self.dim: int | None = None
        self.n_updates = 0

    # -- the public API -------------------------------------------------------------------

    def learn_one(self, x: np.ndarray, label: str) -> None:
        """Learn one view of ``label``; an unknown label starts a new object."""
        vector = check_vector(x, self.dim)
        label = check_label(label)
        self._learn(vector, label)
        self.dim = vector.size
        self.n_updates += 1

    def predict_one(self, x: np.ndarray) -> str | None:
        """The best label in the closed set (None only when the memory is empty)."""
        return self.recognize(x).label

    def predict_proba_one(self, x: np.ndarray) -> dict[str, float]:
        vector = check_vector(x, self.dim)
        if self._is_empty():
            return {}
        return self._proba(vector)

    def predict_many(self, xs: np.ndarray) -> list[str | None]:
        """Closed-set labels for a batch (evaluation); subclasses may vectorise it."""
        return [self.predict_one(x) for x in np.asarray(xs)]

    def recognize(self, x: np.ndarray) -> Recognition:
        vector = check_vector(x, self.dim)
        if self._is_empty():
            return Recognition(None, 0.0, math.inf, True, None)
        return self._recognize(vector)

    def forget(self, label: str) -> None:
        label = check_label(label)
        if label not in self.labels():
            raise LabelError(self._unknown_label_message(label))
        self._forget(label)

    def relabel(self, old: str, new: str) -> None:
        """Rename ``old`` to ``new``; if ``new`` is known the two objects become one."""
        old, new = check_label(old), check_label(new)
        if old not in self.labels():
            raise LabelError(self._unknown_label_message(old))
        if old == new:
            return
        self._merge_labels(old, new)

    def labels(self) -> list[str]:
        return sorted(self._label_sizes())

    def stats(self) -> LearnerStats:
        sizes = self._label_sizes()
        return LearnerStats(
            n_labels=len(sizes),
            stored_vectors=sum(sizes.values()),
            max_vectors_per_class=max(sizes.values(), default=0),
            n_updates=self.n_updates,
            per_label=dict(sorted(sizes.items())),
        )

    def params(self) -> dict[str, Any]:
        """Constructor arguments, JSON-serialisable: enough to build an equal empty learner."""
        return {}

    # -- state, for the SQLite store and the portable file -------------------------------

    def label_state(self, label: str) -> State:
        raise NotImplementedError

    def set_label_state(self, label: str, state: State) -> None:
        raise NotImplementedError

    def global_state(self) -> State:
        state: State = {
            "n_updates": np.array(self.n_updates, dtype=np.int64),
            "dim": np.array(-1 if self.dim is None else self.dim, dtype=np.int64),
        }
        state.update(self._extra_global_state())
        return state

    def set_global_state(self, state: State) -> None:
        self.n_updates = int(state["n_updates"])
        dim = int(state["dim"])
        self.dim = None if dim < 0 else dim
        self._set_extra_global_state(state)

    def merge_global_state(self, state: State) -> None:
        """Fold in the global state of another memory whose labels are joining this one."""
        self.n_updates += int(state["n_updates"])
        if self.dim is None and int(state["dim"]) >= 0:
            self.dim = int(state["dim"])
        self._merge_extra_global_state(state)

    def _merge_extra_global_state(self, state: State) -> None:
        return None

    def save(self, path: str | os.PathLike[str], extra: Mapping[str, Any] | None = None) -> None:
        """Write the whole learner to one portable file (an npz archive, no pickle).

        ``extra`` goes into the file's meta (the store puts the descriptor's name there).
        The file is written to a temporary file of its own beside the target, fsynced and
        renamed, so a crash (or another process saving the same file) leaves one whole file.
        """
        arrays: dict[str, Any] = {
            "meta": _json_array(
                {
                    **(extra or {}),
                    "format": FORMAT_VERSION,
                    "learner": self.name,
                    "params": self.params(),
                    "labels": self.labels(),
                }
            ),
            "global": np.frombuffer(pack_state(self.global_state()), dtype=np.uint8),
        }
        for i, label in enumerate(self.labels()):
            blob = pack_state(self.label_state(label))
            arrays[f"label_{i}"] = np.frombuffer(blob, dtype=np.uint8)
        target = Path(path)
        if target.is_dir():
            raise MemoryInputError(f"{target}: is a folder, not a file to export to")
        if not target.parent.is_dir():
            raise MemoryInputError(f"{target}: no folder {target.parent} to write it in")
        # one temporary name per process and thread; opened as the target would be (umask)
        tmp = target.with_name(f"{target.name}.{os.getpid()}.{threading.get_ident()}.tmp")
        try:
            with open(tmp, "wb") as handle:
                np.savez(handle, **arrays)
                handle.flush()
                os.fsync(handle.fileno())
            os.replace(tmp, target)
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise

    # -- for subclasses -------------------------------------------------------------------

    def _unknown_label_message(self, label: str) -> str:
        known = ", ".join(self.labels()[:10]) or "nothing yet"
        return f"unknown label {label!r} (known: {known})"

    def _extra_global_state(self) -> State:
        return {}

    def _set_extra_global_state(self, state: State) -> None:
        return None

    def _label_sizes(self) -> dict[str, int]:
        raise NotImplementedError

    def _is_empty(self) -> bool:
        """Cheap emptiness check for the per-query path (labels() sorts every label)."""
        return not self._label_sizes()

    def _learn(self, x: np.ndarray, label: str) -> None:
        raise NotImplementedError

    def _forget(self, label: str) -> None:
        raise NotImplementedError

    def _merge_labels(self, old: str, new: str) -> None:
        raise NotImplementedError

    def _recognize(self, x: np.ndarray) -> Recognition:
        raise NotImplementedError

    def _proba(self, x: np.ndarray) -> dict[str, float]:
        rec = self._recognize(x)
        return {} if rec.label is None else {rec.label: rec.confidence}


def read_portable(path: str | os.PathLike[str]) -> tuple[dict[str, Any], State, list[State]]:
    """The meta, global and per-label states of a portable memory file."""
    try:
        with np.load(path, allow_pickle=False) as data:
            meta = _from_json_array(data["meta"])
            global_state = unpack_state(data["global"].tobytes())
            labels: Sequence[str] = meta["labels"]
            states = [unpack_state(data[f"label_{i}"].tobytes()) for i in range(len(labels))]
    except FileNotFoundError:
        raise MemoryInputError(f"{path}: no such file") from None
    except (OSError, ValueError, KeyError, TypeError, EOFError, zipfile.BadZipFile) as exc:
        why = "not an .npz file" if "pickle" in str(exc) else str(exc)  # numpy's advice misleads
        raise MemoryInputError(
            f"{path}: not a teachbot memory export ({why}; write one with teachbot memory export)"
        ) from None
    if not isinstance(meta, dict) or meta.get("format") != FORMAT_VERSION:
        found = meta.get("format") if isinstance(meta, dict) else type(meta).__name__
        raise MemoryInputError(f"{path}: unsupported memory export format {found!r}")
    if (
        not isinstance(meta.get("learner"), str)
        or not isinstance(meta.get("params"), dict)
        or not isinstance(meta.get("labels"), list)
        or not all(isinstance(label, str) for label in meta["labels"])
    ):
        raise MemoryInputError(f"{path}: memory export with a damaged header")
    return meta, global_state, states
