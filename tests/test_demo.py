"""``teachbot demo``: a whole session from synthesised speech through the real recogniser and
photos that ship inside dependencies; a missing TTS engine is one clear line."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest

from teachbot.agent.cli import main
from teachbot.agent.harness.demo import (
    SPOKEN_NAMES,
    DemoError,
    Voice,
    bundled_objects,
    bundled_photos,
    dataset_objects,
)
from teachbot.perception.speech import read_audio


@pytest.fixture
def env(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("TEACHBOT_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    return tmp_path


def test_bundled_photos_give_two_different_crops_each() -> None:
    objects = bundled_objects()
    assert [o.name for o in objects] == ["flower", "temple", "portrait", "gift box"]
    assert all(path.is_file() for _, path in bundled_photos())
    for obj in objects:
        assert obj.teach.ndim == 3 and obj.teach.shape[2] == 3 and obj.teach.dtype == np.uint8
        assert obj.query.shape[0] < obj.teach.shape[0]  # scaled down...
        small = cv2.resize(obj.teach, obj.query.shape[1::-1])
        assert np.abs(small.astype(int) - obj.query).mean() > 5  # ...and shifted: not the same


def test_whole_demo_through_the_cli(env: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for tool in ("flite", "espeak-ng"):
        if shutil.which(tool) is None:
            pytest.skip(f"needs {tool} (apt install {tool})")
    out_dir = env / "out"
    code = main(["demo", "--json", "--tts", "espeak", "--out", str(out_dir)])
    out, err = capsys.readouterr()
    assert code == 0, err
    lines = [json.loads(line) for line in out.splitlines()]
    turns, summary = lines[:-1], lines[-1]["summary"]
    assert all(t["heard"] is not None for t in turns)  # every line went through the recogniser
    said = {t["said"] for t in turns}
    assert {"what is this?", "what do you know?"} <= said
    assert sum(t["expected"]["intent"] == "teach" for t in turns) >= 3
    right, asked = summary["answers_right"]
    assert asked == 6 and right >= 5
    understood, total = summary["commands_understood"]
    assert total == len(turns) and understood >= total - 2
    assert set(summary["known"]) >= {"flower", "temple", "portrait", "gift box"}
    assert 0 < summary["median_reply_ms"] < 1000
    assert summary["wer"] is not None and summary["wer"] < 0.2
    assert "gift box" in turns[-1]["reply"] and turns[-1]["understood"]
    said_wavs = sorted((out_dir / "said").glob("said_*.wav"))
    assert len(said_wavs) == len(turns) and read_audio(said_wavs[0]).size > 8000
    replies = sorted((out_dir / "replies").glob("reply_*.wav"))
    assert len(replies) == sum(bool(t["reply"]) for t in turns)
    assert (out_dir / "session.jsonl").stat().st_size > 0
    assert summary["seconds"] < 60


def test_missing_tts_is_one_clear_line(
    env: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(shutil, "which", lambda name: None)
    code = main(["demo"])
    out, err = capsys.readouterr()
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and "apt install flite" in err and "--voice" in err
    code = main(["demo", "--voice", "espeak-ng:en-us"])
    assert code == 2 and "apt install espeak-ng" in capsys.readouterr().err


@pytest.mark.parametrize("text", ["festival:kal", "flite", "flite:", "rms"])
def test_bad_voice(text: str) -> None:
    with pytest.raises(DemoError, match="--voice"):
        Voice.parse(text)


def test_voice_parse_and_failure(tmp_path: Path) -> None:
    assert Voice.parse("espeak:en-gb") == Voice("espeak-ng", "en-gb")
    if shutil.which("flite") is None:
        pytest.skip("needs flite (apt install flite)")
    with pytest.raises(DemoError, match=r"flite has no voice 'nosuchvoice' \(it has: .*rms"):
        Voice("flite", "nosuchvoice").check()
    if shutil.which("espeak-ng") is None:
        pytest.skip("needs espeak-ng (apt install espeak-ng)")
    with pytest.raises(DemoError, match="espeak-ng:nosuchvoice cannot say 'hello'"):
        Voice("espeak-ng", "nosuchvoice").synthesise("hello", tmp_path / "x.wav")


def test_dataset_objects_teach_one_view_and_query_another(tmp_path: Path) -> None:
    rows = ["path,label,group"]
    for label, colour in (("lemon", (0, 220, 220)), ("obj7", (200, 0, 0)), ("o3", (0, 200, 0))):
        for group in ("g1", "g2"):
            name = f"{label}_{group}.png"
            image = np.full((40, 40, 3), colour, np.uint8)
            image[: 10 if group == "g1" else 20] = 255
            cv2.imwrite(str(tmp_path / name), image)
            rows.append(f"{name},{label},{group}")
    (tmp_path / "manifest.csv").write_text("\n".join(rows) + "\n")
    objects = dataset_objects(tmp_path, count=3)
    assert [o.name for o in objects] == ["lemon", SPOKEN_NAMES[0], SPOKEN_NAMES[1]]
    assert all("g1" in o.source and "g2" in o.source for o in objects)
    assert all(not np.array_equal(o.teach, o.query) for o in objects)


def test_dataset_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["demo", "--dataset", str(tmp_path / "nowhere")])
    err = capsys.readouterr().err
    assert code == 2 and len(err.strip().splitlines()) == 1 and "nowhere" in err
