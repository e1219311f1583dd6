"""Configuration: YAML loaded into frozen dataclasses that reject unknown keys.

Every error names the file and line, so a typo in a robot's config is found at start-up
rather than ignored. Missing keys take the defaults below.
"""

from __future__ import annotations

import dataclasses
import os
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import yaml

from memory.distances import DISTANCES
from memory.learners import LEARNERS

__all__ = [
    "DESCRIPTOR_CHOICES",
    "ConfigError",
    "DescriptorConfig",
    "MemoryConfig",
    "TeachbotConfig",
    "default_cache_dir",
    "load_config",
]


#: The descriptor engines (perception.descriptors.DESCRIPTOR_NAMES, kept here so that
#: reading a config does not import OpenCV; a test checks that the two agree).
DESCRIPTOR_CHOICES = ("hcrgb", "hsv", "cnn", "fused")


class ConfigError(ValueError):
    """A configuration file that cannot be used; the message starts with ``file:line:``."""


def default_cache_dir() -> Path:
    """``$TEACHBOT_CACHE_DIR``, else ``$XDG_CACHE_HOME/teachbot`` (``~/.cache/teachbot``)."""
    if os.environ.get("TEACHBOT_CACHE_DIR"):
        return Path(os.environ["TEACHBOT_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "teachbot"


@dataclass(frozen=True)
class MemoryConfig:
    """The persistent object memory."""

    path: str | None = None
    """The SQLite file; None: ``$XDG_DATA_HOME/teachbot/memory.sqlite``."""
    learner: str = field(default="incremental", metadata={"choices": tuple(LEARNERS)})
    """Which learner a new memory uses (see ``memory.LEARNERS``)."""
    cap: int | None = field(default=20, metadata={"min": 1})
    """Clusters kept per object by the incremental learners (None: unbounded)."""
    n: int = field(default=3, metadata={"min": 1})
    """The paper's schedule: merge on n updates, replace on the (n+1)-th."""
    k: int = field(default=3, metadata={"min": 1})
    """Neighbours that vote in recognition."""
    distance: str = field(default="auto", metadata={"choices": ("auto", *DISTANCES)})
    """euclidean | cosine | hellinger | chi2 | auto (hellinger for histograms, else cosine)."""
    unknown_threshold: float | None = field(default=None, metadata={"min": 0.0})
    """Fixed open-set distance threshold; None calibrates it from the data."""
    synchronous: str = field(default="FULL", metadata={"choices": ("FULL", "NORMAL", "EXTRA")})
    """SQLite synchronous mode: FULL survives power loss, NORMAL only process crashes."""


@dataclass(frozen=True)
class DescriptorConfig:
    """How an object view becomes a vector."""

    name: str = field(default="hcrgb", metadata={"choices": DESCRIPTOR_CHOICES})
    """hcrgb | hsv | cnn | fused."""
    cache: bool = True
    """Keep computed descriptors in a cache file keyed by image content."""


@dataclass(frozen=True)
class TeachbotConfig:
    """The whole configuration file."""

    memory: MemoryConfig = field(default_factory=MemoryConfig)
    """The object memory."""
    descriptor: DescriptorConfig = field(default_factory=DescriptorConfig)
    """The view descriptor."""


T = TypeVar("T")


class _LineLoader(yaml.SafeLoader):
    """A safe loader whose mappings remember the line of each key."""


class _Mapping(dict[str, Any]):
    lines: dict[str, int]
    line: int


def _construct_mapping(loader: _LineLoader, node: yaml.MappingNode) -> _Mapping:
    loader.flatten_mapping(node)
    result = _Mapping()
    result.lines = {}
    result.line = node.start_mark.line + 1
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if not isinstance(key, str):
            raise ConfigError(f"{node.start_mark.line + 1}: keys must be strings, got {key!r}")
        if key in result:
            raise ConfigError(f"{key_node.start_mark.line + 1}: duplicate key {key!r}")
        result[key] = loader.construct_object(value_node, deep=True)
        result.lines[key] = key_node.start_mark.line + 1
    return result


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _check_type(value: Any, annotation: Any, where: str) -> Any:
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        options = typing.get_args(annotation)
        if value is None and type(None) in options:
            return None
        errors = []
        for option in options:
            if option is type(None):
                continue
            try:
                return _check_type(value, option, where)
            except ConfigError as exc:
                errors.append(str(exc))
        raise ConfigError(errors[0] if errors else f"{where}: bad value {value!r}")
    if annotation is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{where}: expected true or false, got {value!r}")
        return value
    if annotation is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where}: expected an integer, got {value!r}")
        return value
    if annotation is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(f"{where}: expected a number, got {value!r}")
        return float(value)
    if annotation is str:
        if not isinstance(value, str):
            raise ConfigError(f"{where}: expected a string, got {value!r}")
        return value
    raise ConfigError(f"{where}: unsupported setting type {annotation!r}")


def _build(cls: type[T], data: Any, source: str, section: str, line: int) -> T:
    if data is None:
        data = _Mapping()
        data.lines, data.line = {}, line
    if not isinstance(data, dict):
        raise ConfigError(f"{source}:{line}: {section or 'the file'} must be a mapping")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    lines = getattr(data, "lines", {})
    values: dict[str, Any] = {}
    for key, value in data.items():
        key_line = lines.get(key, line)
        dotted = f"{section}.{key}" if section else key
        if key not in fields:
            known = ", ".join(sorted(fields))
            raise ConfigError(f"{source}:{key_line}: unknown key {dotted!r} (known: {known})")
        annotation = hints[key]
        if dataclasses.is_dataclass(annotation):
            values[key] = _build(annotation, value, source, dotted, key_line)  # type: ignore[arg-type]
        else:
            where = f"{source}:{key_line}: {dotted}"
            values[key] = _check_type(value, annotation, where)
            choices = fields[key].metadata.get("choices")
            if choices is not None and values[key] not in choices:
                raise ConfigError(f"{where}: {value!r} is not one of {', '.join(choices)}")
            low = fields[key].metadata.get("min")
            if low is not None and values[key] is not None and values[key] < low:
                raise ConfigError(f"{where}: must be at least {low}, got {value!r}")
    return cls(**values)


def load_config(path: str | os.PathLike[str] | None = None) -> TeachbotConfig:
    """Read a config file; None gives the defaults."""
    if path is None:
        return TeachbotConfig()
    source = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"{source}: no such config file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{source}: cannot read ({exc})") from None
    try:
        data = yaml.load(text, Loader=_LineLoader)
    except ConfigError as exc:
        raise ConfigError(f"{source}:{exc}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"{source}:{mark.line + 1}" if mark is not None else source
        problem = getattr(exc, "problem", None) or str(exc)
        raise ConfigError(f"{where}: not valid YAML ({problem})") from None
    return _build(TeachbotConfig, data, source, "", 1)
