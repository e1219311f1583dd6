"""Where teachbot keeps its files: the one place that resolves the memory and cache paths.

XDG base-directory rules: ``$XDG_DATA_HOME`` (default ``~/.local/share``) holds the memory,
``$XDG_CACHE_HOME`` (default ``~/.cache``) the descriptor and patch caches; a relative XDG
value is ignored, as the specification says. ``$TEACHBOT_CACHE_DIR`` overrides the cache folder.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

from teachbot.agent.config import ConfigError, TeachbotConfig

__all__ = [
    "cache_dir",
    "data_dir",
    "descriptor_cache_path",
    "expand_user",
    "is_memory_url",
    "memory_path",
    "replica_path",
    "whisper_cache_dir",
]


def expand_user(text: str, where: str) -> Path:
    """``~`` and ``~user`` expanded; a user with no home folder is a ConfigError naming it."""
    try:
        return Path(text).expanduser()
    except RuntimeError:  # pathlib: "Could not determine home directory."
        raise ConfigError(f"{where}: {text}: no such user's home folder") from None


def _xdg(variable: str, default: Path) -> Path:
    value = os.environ.get(variable)
    return Path(value) if value and Path(value).is_absolute() else default


def data_dir() -> Path:
    """``$XDG_DATA_HOME/teachbot``."""
    return _xdg("XDG_DATA_HOME", Path.home() / ".local" / "share") / "teachbot"


def cache_dir() -> Path:
    """``$TEACHBOT_CACHE_DIR``, else ``$XDG_CACHE_HOME/teachbot``."""
    explicit = os.environ.get("TEACHBOT_CACHE_DIR")
    if explicit:
        return expand_user(explicit, "TEACHBOT_CACHE_DIR")
    return _xdg("XDG_CACHE_HOME", Path.home() / ".cache") / "teachbot"


def whisper_cache_dir() -> Path:
    """Where a Whisper model split over wheels is assembled (``bundled:base``)."""
    return cache_dir() / "whisper"


def descriptor_cache_path() -> Path:
    """The descriptor cache (vectors keyed by image content)."""
    return cache_dir() / "descriptors.sqlite"


def replica_path(url: str, config: TeachbotConfig) -> Path | None:
    """Where a fleet memory's replica is kept (``memory.replica``): auto is one file per
    server URL (its password left out) in the cache folder; none keeps it in RAM only."""
    choice = config.memory.replica
    if choice == "none":
        return None
    if choice != "auto":
        if not choice.strip():
            raise ConfigError("memory.replica: empty; say none to keep no replica file")
        return expand_user(choice, "memory.replica")
    from teachbot.memory.pg_connection import display_url

    key = hashlib.sha256(display_url(url).encode("utf-8")).hexdigest()[:16]
    return cache_dir() / "replicas" / f"{key}.npz"


def is_memory_url(value: object) -> bool:
    """A server memory (``postgresql://USER@HOST:PORT/DB``) rather than a file."""
    return isinstance(value, str) and value.startswith(("postgresql://", "postgres://"))


def memory_path(explicit: str | os.PathLike[str] | None, config: TeachbotConfig) -> Path | str:
    """The memory to use: ``explicit`` (``--memory``), else the config's ``memory.path``, else
    ``memory.sqlite`` in the data folder. An empty path is refused, never taken as "here".
    A ``postgresql://`` URL is returned untouched, as a string (a Path would fold its ``//``)."""
    for value, where in ((explicit, "--memory"), (config.memory.path, "memory.path")):
        if value is None:
            continue
        text = os.fspath(value)
        if not text.strip():
            raise ConfigError(f"{where}: an empty path names no memory")
        if is_memory_url(text):
            return text
        path = expand_user(text, where)
        if path.exists() and not (path.is_file() or path.is_dir()):  # a folder: its own error
            raise ConfigError(f"{where}: {path}: not a memory file (a device or a pipe?)")
        return path
    return data_dir() / "memory.sqlite"
