"""The incremental object memory (Azagra et al. 2018), its baselines, persistence and evaluation.

Light to import: numpy only (scikit-learn is imported when the SVM baseline first fits).
"""

from memory.base import (
    LabelError,
    LearnerStats,
    MemoryInputError,
    ObjectLearner,
    ObjectMemory,
    Recognition,
    load_learner,
)
from memory.distances import DISTANCES
from memory.learners import (
    CRITERIA,
    LEARNERS,
    IncrementalClusterMemory,
    NearestClassMean,
    OfflineKNN,
    OfflineSVM,
    StreamingLDA,
    make_learner,
)
from memory.store import MemoryEvent, MemoryStore, MemoryStoreError, default_memory_path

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
    "NearestClassMean",
    "ObjectLearner",
    "ObjectMemory",
    "OfflineKNN",
    "OfflineSVM",
    "Recognition",
    "StreamingLDA",
    "default_memory_path",
    "load_learner",
    "make_learner",
]
