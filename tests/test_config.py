"""Configuration: YAML into frozen dataclasses; unknown keys and bad values name file and line."""

from __future__ import annotations

import dataclasses

import pytest

from teachbot.agent.config import (
    DESCRIPTOR_CHOICES,
    ConfigError,
    MemoryConfig,
    TeachbotConfig,
    load_config,
)


def test_defaults_without_a_file() -> None:
    config = load_config(None)
    assert config == TeachbotConfig()
    assert config.memory.cap == 20 and config.memory.learner == "incremental"
    with pytest.raises(dataclasses.FrozenInstanceError):
        config.memory.cap = 3  # type: ignore[misc]


def test_values_are_read(tmp_path) -> None:
    path = tmp_path / "c.yaml"
    path.write_text(
        "memory:\n  cap: null\n  k: 5\n  unknown_threshold: 1\ndescriptor:\n  name: cnn\n"
    )
    config = load_config(path)
    assert config.memory == MemoryConfig(cap=None, k=5, unknown_threshold=1.0)
    assert config.descriptor.name == "cnn"


@pytest.mark.parametrize(
    "text, message",
    [
        ("memory:\n  cap: 4\n  colour: red\n", ":3: unknown key 'memory.colour'"),
        ("memroy:\n  cap: 4\n", ":1: unknown key 'memroy'"),
        ("memory:\n  cap: four\n", ":2: memory.cap: expected an integer"),
        ("memory:\n  cap: true\n", ":2: memory.cap: expected an integer"),
        ("memory:\n  learner: deep\n", ":2: memory.learner: 'deep' is not one of"),
        ("memory:\n  cap: 0\n", ":2: memory.cap: must be at least 1"),
        ("memory:\n  k: -2\n", ":2: memory.k: must be at least 1"),
        ("memory:\n  unknown_threshold: -0.5\n", ":2: memory.unknown_threshold: must be at least"),
        ("descriptor:\n  name: sift\n", ":2: descriptor.name: 'sift' is not one of"),
        ("memory: [1, 2]\n", ":1: memory must be a mapping"),
        ("memory:\n  cap: 3\n  cap: 4\n", "duplicate key 'cap'"),
        ("memory:\n  cap: [\n", "not valid YAML"),
        ("- a\n- b\n", "the file must be a mapping"),
    ],
)
def test_errors_name_file_and_line(tmp_path, text: str, message: str) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as info:
        load_config(path)
    assert str(info.value).startswith(str(path)) and message in str(info.value)


def test_missing_file() -> None:
    with pytest.raises(ConfigError, match="no such config file"):
        load_config("/no/such/teachbot.yaml")


def test_empty_file_is_defaults(tmp_path) -> None:
    path = tmp_path / "empty.yaml"
    path.write_text("")
    assert load_config(path) == TeachbotConfig()


def test_descriptor_choices_match_the_engines() -> None:
    from teachbot.perception.descriptors import DESCRIPTOR_NAMES

    assert tuple(DESCRIPTOR_CHOICES) == tuple(DESCRIPTOR_NAMES)
