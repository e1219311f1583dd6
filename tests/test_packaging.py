"""One import name (issue 22): the wheel puts one top-level package, ``teachbot``, into
site-packages, with every room, its data files, and nothing generic beside it."""

from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.slow
def test_the_wheel_installs_one_import_name(tmp_path: Path) -> None:
    pytest.importorskip("setuptools", reason="building the wheel needs setuptools")
    source = tmp_path / "source"  # built from a copy: setuptools writes build/ where it builds
    for part in ("agent", "dialogue", "perception", "memory", "teachbot"):
        shutil.copytree(
            ROOT / part, source / part, symlinks=True, ignore=shutil.ignore_patterns("__pycache__")
        )
    for part in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / part, source / part)
    done = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
         "-w", str(tmp_path), str(source)],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    (wheel,) = tmp_path.glob("teachbot-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert {n.split("/")[0] for n in names} == {
        "teachbot",
        wheel.name.split("-py3")[0] + ".dist-info",
    }
    for room in ("agent", "dialogue", "perception", "memory"):
        assert f"teachbot/{room}/__init__.py" in names
    for data in (
        "teachbot/dialogue/data/grammar_en.yaml",
        "teachbot/dialogue/data/replies_en.yaml",
        "teachbot/dialogue/data/trained_en.json",
        "teachbot/agent/service/static/app.js",
        "teachbot/py.typed",
        "teachbot/common.py",
        "teachbot/__main__.py",
    ):
        assert data in names, data
    entry = (
        zipfile.ZipFile(wheel)
        .read(next(n for n in names if n.endswith("entry_points.txt")))
        .decode()
    )
    assert "teachbot = teachbot.agent.cli:run" in entry


def test_importing_a_room_stays_light_and_logs_under_one_root() -> None:
    code = (
        "import sys, logging, teachbot.memory, teachbot.dialogue.understanding\n"
        "heavy = [m for m in ('torch', 'cv2', 'mediapipe', 'faster_whisper', 'teachbot.agent')"
        " if m in sys.modules]\n"
        "generic = [m for m in sys.modules if m.split('.')[0] in"
        " ('agent', 'memory', 'dialogue', 'perception')]\n"
        "import teachbot\n"
        "handlers = logging.getLogger('teachbot').handlers\n"
        "print(heavy, generic, [type(h).__name__ for h in handlers], teachbot.__version__ != '')\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split("\n")[0] == "[] [] ['NullHandler'] True"
