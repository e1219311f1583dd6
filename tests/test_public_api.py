"""The public face: ``import teachbot`` gives what an embedder needs, typed, with one error base."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np

import teachbot


def test_all_names_resolve_and_are_documented() -> None:
    for name in teachbot.__all__:
        obj = getattr(teachbot, name)
        if name != "__version__":
            assert (obj.__doc__ or "").strip(), f"teachbot.{name} has no docstring"


def test_py_typed_ships() -> None:
    assert (Path(teachbot.__file__).parent / "py.typed").is_file()


def test_every_input_error_derives_from_the_base() -> None:
    from teachbot.agent.config import ConfigError
    from teachbot.memory.base import LabelError
    from teachbot.perception.speech import AudioError
    from teachbot.perception.vision.images import ImageError

    for cls in (ConfigError, LabelError, AudioError, ImageError):
        assert issubclass(cls, teachbot.TeachbotError)
    assert not issubclass(teachbot.AgentError, teachbot.TeachbotError)  # misuse is a bug


def test_the_docstring_example_runs(tmp_path: Path) -> None:
    rgb = np.zeros((32, 32, 3), np.uint8)
    rgb[8:24, 8:24] = (200, 30, 30)
    config = teachbot.TeachbotConfig()
    with teachbot.Agent(config, memory_path=tmp_path / "m.sqlite").setup() as agent:
        view = teachbot.ObjectView("mug.png", image=rgb)
        agent.see(teachbot.Interaction(teachbot.InteractionKind.SHOW, time=0.0, views=(view,)))
        result = agent.hear(teachbot.Utterance("this is a mug", start=0.2, end=1.0))
        assert "mug" in result.text.lower()
        assert [c.label for c in result.changes] == ["mug"]


def test_import_is_light() -> None:
    code = (
        "import sys, teachbot\n"
        "engines = ('torch', 'cv2', 'mediapipe', 'pocketsphinx', 'vosk')\n"
        "heavy = [m for m in engines if m in sys.modules]\n"
        "print(','.join(heavy))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""
