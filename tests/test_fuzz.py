"""The fuzz and hostile-input suites' short form (issue 27), in CI: text, WAV and image fuzz of
the public API with only the project's own errors allowed, and hostile command lines that must
each be exit 2 with one line, within a few seconds, the memory unchanged.

The long form (400+ CLI cases, 2,000 WAVs, 1,000 images, 5,000 texts) is
``python benchmarks/bench_hostile.py``. First run on the unchanged code (eade909): 235 of
2,000 mutated WAVs raised a bare RuntimeError; of the CLI cases, every deep-YAML, non-UTF-8
grammar, ``wait:``-overflow, 4 GB-chunk WAV, surrogate-label, ``~nosuchuser`` and bad Wyoming
URI case was a traceback, and the FIFO and /dev/zero configs hung.
"""

from __future__ import annotations

import os
import random
from pathlib import Path

import numpy as np
import pytest

from tests import hostile

SHORT = int(os.environ.get("TEACHBOT_FUZZ_SCALE", "1"))


@pytest.fixture(autouse=True)
def _env(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("TEACHBOT_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))


def test_mutated_wavs_are_read_or_refused_with_audio_error(tmp_path: Path) -> None:
    outcome = hostile.run_wavs(tmp_path, 300 * SHORT, seed=1)
    assert not outcome.foreign, outcome.foreign[:5]
    assert outcome.refused > 50 and outcome.accepted > 20  # both paths were exercised


def test_mutated_images_are_decoded_or_refused(tmp_path: Path) -> None:
    outcome = hostile.run_images(60 * SHORT, seed=1)
    assert not outcome.foreign, outcome.foreign[:5]
    assert outcome.refused > 10


def test_hostile_texts_never_raise_a_foreign_error(tmp_path: Path) -> None:
    outcome = hostile.run_texts(tmp_path / "memory.sqlite", 600 * SHORT, seed=1)
    assert not outcome.foreign, outcome.foreign[:5]


def test_hostile_command_lines_are_one_line_exit_2_memory_unchanged(tmp_path: Path) -> None:
    import cv2

    from teachbot.agent.cli import main

    image = tmp_path / "view.png"
    cv2.imwrite(str(image), np.full((32, 32, 3), 120, np.uint8))
    memory = tmp_path / "memory.sqlite"
    assert main(["memory", "--memory", str(memory), "learn", "--label", "mug", str(image)]) == 0
    cases = hostile.cli_cases(tmp_path / "files", memory, image)
    assert len(cases) >= 400
    sample = random.Random(1).sample(cases, min(len(cases), 80 * SHORT))
    outcome, lines = hostile.run_cli(sample, memory)
    assert not outcome.foreign, outcome.foreign[:5]
    assert not any("Traceback" in line for line in lines)
