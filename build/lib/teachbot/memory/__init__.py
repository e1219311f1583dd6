"""The memory room: the incremental object memory (Azagra et al. 2018), its baselines,
persistence and evaluation.

``base`` (the river-shaped learner API), ``distances``, ``learners`` (one family per module and
the registry), ``store`` (SQLite), ``evaluation`` (manifests, the paper's protocol, its report)
and ``errors`` (``TeachbotError``, the one error base). The bottom room: it imports nothing else
of teachbot's. Light to import: numpy only (scikit-learn is imported when the SVM baseline first
fits). See docs/memory.md.
"""

from teachbot.common import TeachbotError
from teachbot.memory.base import (
    LabelError,
    LearnerStats,
    MemoryInputError,
    ObjectLearner,
    ObjectMemory,
    Recognition,
)
from teachbot.memory.distances import DISTANCES, auto_distance
from teachbot.memory.learners import (
    CRITERIA,
    LEARNERS,
    IncrementalClusterMemory,
    NearestClassMean,
    OfflineKNN,
    OfflineSVM,
    StreamingLDA,
    learner_params,
    load_learner,
    make_learner,
)
from teachbot.memory.persistence import MemoryUnavailableError
from teachbot.memory.store import MemoryEvent, MemoryStore, MemoryStoreError, default_memory_path

__all__ = [
    "CRITERIA",
    "DISTANCES",
    "LEARNERS",
    "IncrementalClusterMemory",
    "LabelError",
    "LearnerStats",
    "MemoryEvent",
    "MemoryInputError",
    "MemoryStore",
    "MemoryStoreError",
    "MemoryUnavailableError",
    "NearestClassMean",
    "ObjectLearner",
    "ObjectMemory",
    "OfflineKNN",
    "OfflineSVM",
    "Recognition",
    "StreamingLDA",
    "TeachbotError",
    "auto_distance",
    "default_memory_path",
    "learner_params",
    "load_learner",
    "make_learner",
]
