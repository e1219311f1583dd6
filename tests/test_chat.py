"""``teachbot chat``: typed lines in, ``robot: ...`` lines out, the memory kept between runs."""

from __future__ import annotations

import io
import subprocess
import sys
from pathlib import Path

import pytest

from teachbot.agent.cli import main

ROOT = Path(__file__).resolve().parents[1]
VIEWS = ROOT / "scenarios" / "views"


def chat(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], memory: Path, text: str
) -> tuple[int, list[str], str]:
    monkeypatch.setattr(sys, "stdin", io.StringIO(text))
    code = main(["chat", "--memory", str(memory)])
    out, err = capsys.readouterr()
    return code, out.splitlines(), err


def test_teach_ask_and_remember_across_sessions(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    memory = tmp_path / "m.sqlite"
    text = (
        "hello\n"
        f"/show {VIEWS / 'apple_1.png'}\n"
        "this is an apple\n"
        f"/show {VIEWS / 'apple_2.png'}\n"
        "\n"
        f"/show {VIEWS / 'mug_1.png'}\n"
        "it's a beautiful day\n"
        "no\n"
        f"/point {VIEWS / 'apple_3.png'}\n"
        "what is this please\n"
    )
    code, lines, err = chat(monkeypatch, capsys, memory, text)
    assert code == 0 and err == ""
    assert lines and all(line.startswith("robot: ") for line in lines)
    joined = "\n".join(lines)
    assert "apple" in lines[1] and "another side" in joined  # one view: asks to turn it
    assert "more of the apple" in joined or "another side of the apple" in joined
    assert "beautiful day" not in joined.lower()  # chatter: neither asked back nor learned
    assert lines[-1].lower().startswith("robot: this is an apple") or "apple" in lines[-1]
    code, lines, _ = chat(monkeypatch, capsys, memory, "what do you know?\n")
    assert lines == ["robot: I know one object: apple."]


def test_waiting_for_the_object_speaks_and_bad_lines_do_not_stop_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    text = (
        f"this is a kettle\n/show does-not-exist.png\n/wave\n/show\n/show {VIEWS / 'mug_1.png'}\n\n"
    )
    code, lines, err = chat(monkeypatch, capsys, tmp_path / "m.sqlite", text)
    assert code == 0
    assert lines[0] == "robot: Show me the kettle." or "kettle" in lines[0]
    assert "kettle" in "\n".join(lines[1:])  # learned when shown
    assert len(err.strip().splitlines()) == 3 and "does-not-exist.png" in err


def test_the_console_script_reads_stdin_to_the_end(tmp_path: Path) -> None:
    result = subprocess.run(
        [sys.executable, "-m", "teachbot", "chat", "--memory", str(tmp_path / "m.sqlite")],
        input="hi\nwhat do you know\n",
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=False,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[-1] == "robot: I don't know any objects yet."
