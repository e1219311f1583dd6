"""The CLI's reliability pass: hostile files are refused fast, bugs keep their traceback, the
engines' native chatter stays off the terminal, a closed pipe ends quietly."""

from __future__ import annotations

import os
import shlex
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from teachbot.agent.cli import main
from tests.conftest import SHARED_DATA

ROOT = Path(__file__).resolve().parents[1]

BOMB = "\n".join(
    [
        'a: &a ["x", "x", "x", "x", "x", "x", "x", "x", "x"]',
        *(
            f"{name}: &{name} [{', '.join([f'*{prev}'] * 9)}]"
            for prev, name in zip("abcdefgh", "bcdefghi", strict=True)
        ),
    ]
)


def teachbot(*argv: str, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    """The console command as a person runs it (``python -m teachbot`` = the ``teachbot``
    script)."""
    return subprocess.run(
        [sys.executable, "-m", "teachbot", *argv],
        input=stdin,
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=False,
        timeout=120,
    )


def one_line_error(capsys: pytest.CaptureFixture[str], argv: list[str]) -> str:
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err, err
    assert err.startswith("teachbot: error: ") and "error: teachbot:" not in err, err
    return err


def test_alias_bomb_config_is_refused_in_well_under_a_second(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text(BOMB + "\n", encoding="utf-8")
    started = time.perf_counter()
    err = one_line_error(capsys, ["--config", str(bomb), "parse", "hello"])
    assert time.perf_counter() - started < 1.0
    assert str(bomb) in err and "alias" in err


def test_alias_bomb_scenario_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text("name: bomb\n" + BOMB + "\nturns:\n  - say: hi\n", encoding="utf-8")
    err = one_line_error(capsys, ["scenario", str(bomb)])
    assert str(bomb) in err and "alias" in err


def test_small_aliases_still_work(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    config = tmp_path / "c.yaml"
    config.write_text("dialogue: &d\n  sure_at: 0.7\n", encoding="utf-8")
    assert main(["--config", str(config), "parse", "what is this"]) == 0
    assert '"intent": "query"' in capsys.readouterr().out


@pytest.mark.parametrize("value", [".nan", ".inf", "-.inf", ".NaN"])
def test_non_finite_config_values_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], value: str
) -> None:
    config = tmp_path / "c.yaml"
    config.write_text(f"memory:\n  unknown_threshold: {value}\n", encoding="utf-8")
    err = one_line_error(capsys, ["--config", str(config), "parse", "hi"])
    assert "memory.unknown_threshold" in err and "finite" in err


def test_empty_memory_path_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    err = one_line_error(capsys, ["memory", "--memory", "", "list"])
    assert "--memory" in err
    assert list(tmp_path.iterdir()) == []


def test_a_bug_keeps_its_traceback(monkeypatch: pytest.MonkeyPatch) -> None:
    """Only input errors are exit 2; a programming error is not disguised as one."""
    from teachbot.agent.cli import dialogue

    def broken(*args: object) -> int:
        raise ZeroDivisionError("a bug")

    monkeypatch.setattr(dialogue, "_cmd_parse", broken)
    with pytest.raises(ZeroDivisionError):
        main(["parse", "hello"])


def test_version_and_doubled_prefix(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0
    assert capsys.readouterr().out.startswith("teachbot ")
    one_line_error(capsys, ["no-such-command"])


def test_closed_pipe_ends_quietly() -> None:
    lines = "this is a mug\n" * 20000
    reader = subprocess.Popen(["head", "-1"], stdin=subprocess.PIPE, stdout=subprocess.PIPE)
    writer = subprocess.run(
        [sys.executable, "-m", "teachbot", "parse", "-"],
        input=lines.encode(),
        stdout=reader.stdin,
        stderr=subprocess.PIPE,
        cwd=ROOT,
        check=False,
        timeout=120,
    )
    assert reader.stdin is not None and reader.stdout is not None
    reader.stdin.close()
    first = reader.stdout.read().decode()
    reader.wait(timeout=30)
    assert '"label": "mug"' in first
    assert writer.returncode == 0 and writer.stderr == b"", writer.stderr.decode()


@pytest.mark.shared_data
def test_engine_chatter_stays_off_the_terminal() -> None:
    frame = SHARED_DATA / "pointing_nico" / "frames" / "frame5.jpg"
    if not frame.is_file():
        pytest.skip(f"needs {frame} (../shared/data is absent here)")
    quiet = teachbot("perceive", str(frame))
    assert quiet.returncode == 0 and '"interaction"' in quiet.stdout
    assert quiet.stderr == "", quiet.stderr
    loud = teachbot("--verbose", "perceive", str(frame))
    assert loud.returncode == 0
    assert "TensorFlow Lite" in loud.stderr or "W0000" in loud.stderr


def test_errors_still_reach_the_terminal_through_the_filter(tmp_path: Path) -> None:
    result = teachbot("perceive", str(tmp_path / "missing.png"))
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and str(tmp_path / "missing.png") in result.stderr


def test_every_argument_has_plain_help() -> None:
    """--help explains every argument, in plain text (no reStructuredText markup)."""
    import argparse

    from teachbot.agent.cli import build_parser

    missing: list[str] = []

    def walk(parser: argparse.ArgumentParser, path: str) -> None:
        if "``" in (parser.description or ""):
            missing.append(f"{path}: RST markup in the description")
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                for name, sub in action.choices.items():
                    walk(sub, f"{path} {name}")
            elif action.dest != "help" and not action.help:
                missing.append(f"{path} {action.option_strings or action.dest}")
            elif action.help and "``" in action.help:
                missing.append(f"{path} {action.dest}: RST markup")

    walk(build_parser(), "teachbot")
    assert missing == []


def test_wrong_memory_commands_change_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A rename to the same name, an export into a missing folder and an import of the memory
    file itself are exit 2 with one line, and the memory file is byte for byte as it was."""
    from PIL import Image

    image = tmp_path / "red.png"
    Image.new("RGB", (32, 32), (200, 30, 30)).save(image)
    memory = tmp_path / "m.sqlite"
    assert main(["memory", "--memory", str(memory), "learn", "--label", "cup", str(image)]) == 0
    capsys.readouterr()
    before = memory.read_bytes()
    err = one_line_error(capsys, ["memory", "--memory", str(memory), "relabel", "cup", "cup"])
    assert "already called" in err
    missing = tmp_path / "no" / "such" / "x.npz"
    err = one_line_error(capsys, ["memory", "--memory", str(memory), "export", str(missing)])
    assert str(missing.parent) in err and ".tmp" not in err
    err = one_line_error(capsys, ["memory", "--memory", str(memory), "import", str(memory)])
    assert "not a teachbot memory export" in err and "pickle" not in err
    assert memory.read_bytes() == before


# -- issue 27: hostile input from the shell ----------------------------------------------


def _child(argv: list[str], tmp: Path, **kwargs: object) -> subprocess.CompletedProcess[bytes]:
    """``python -m teachbot`` with raw bytes (argv that is not UTF-8, closed descriptors)."""
    from tests.hostile import env_for

    return subprocess.run(
        [sys.executable, "-m", "teachbot", *argv],
        capture_output=True,
        cwd=ROOT,
        env=env_for(tmp),
        timeout=30,
        check=False,
        **kwargs,  # type: ignore[arg-type]
    )


def _one_line(result: subprocess.CompletedProcess[bytes]) -> str:
    err = result.stderr.decode("utf-8", "replace")
    assert result.returncode == 2, (result.returncode, err)
    assert len(err.strip().splitlines()) == 1 and err.startswith("teachbot: error: "), err
    return err


def test_fifos_and_devices_are_refused_not_waited_on(tmp_path: Path) -> None:
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    for argv in (
        ["--config", str(fifo), "parse", "hi"],
        ["scenario", str(fifo)],
        ["--config", "/dev/zero", "parse", "hi"],
        ["memory", "--memory", "/dev/zero", "list"],
    ):
        started = time.monotonic()
        err = _one_line(_child(argv, tmp_path))
        assert time.monotonic() - started < 10, argv
        assert "regular file" in err or "device" in err, err


def test_closed_stdout_and_stdin_are_exit_2_and_change_nothing(tmp_path: Path) -> None:
    import cv2
    import numpy as np

    from tests.hostile import env_for

    image = tmp_path / "view.png"
    cv2.imwrite(str(image), np.full((32, 32, 3), 120, np.uint8))
    memory = tmp_path / "m.sqlite"
    learn = (
        f"memory --memory {shlex.quote(str(memory))} learn --label mug {shlex.quote(str(image))}"
    )
    for command in ("parse hi >&-", f"{learn} >&-", "parse - <&-"):
        result = subprocess.run(
            ["bash", "-c", f"exec {shlex.quote(sys.executable)} -m teachbot {command}"],
            capture_output=True, cwd=ROOT, env=env_for(tmp_path), timeout=30, check=False,
        )  # fmt: skip
        _one_line(result)
    assert not memory.exists()  # memory learn refused before it committed anything


def test_bytes_that_are_not_utf8_in_argv_are_refused(tmp_path: Path) -> None:
    import cv2
    import numpy as np

    image = tmp_path / "view.png"
    cv2.imwrite(str(image), np.full((32, 32, 3), 120, np.uint8))
    memory = tmp_path / "m.sqlite"
    argv = [b"memory", b"--memory", str(memory).encode(), b"learn", b"--label", b"mug\xff",
            str(image).encode()]  # fmt: skip
    err = _one_line(_child(argv, tmp_path))  # type: ignore[arg-type]
    assert "UTF-8" in err
    assert not memory.exists()


@pytest.mark.parametrize(
    ("argv", "says"),
    [
        (["wyoming", "--uri", "tcp://127.0.0.1:99999"], "0..65535"),
        (["wyoming", "--uri", "tcp://[::1"], "IPv6"),
        (["memory", "--memory", "~nosuchuser/x", "list"], "nosuchuser"),
        (["eval", "--dataset", ".", "--k", "-1"], "positive"),
    ],
)
def test_bad_values_are_one_line(
    argv: list[str], says: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    started = time.monotonic()
    assert says in one_line_error(capsys, argv)
    assert time.monotonic() - started < 3


def test_hostile_files_are_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from tests.hostile import base_wav, hostile_files

    files = hostile_files(tmp_path / "files")
    for argv, says in (
        (["--config", str(files["config-grammar-not-utf8"]), "parse", "hi"], "UTF-8"),
        (["--config", str(files["deep-list"]), "parse", "hi"], "nested"),
        (["--config", str(files["config-grammar-deep"]), "parse", "hi"], "nested"),
        (["scenario", str(files["wait-400-digits"])], "wait"),
        (["--config", str(files["big"]), "parse", "hi"], "MiB"),
    ):
        assert says in one_line_error(capsys, argv), argv
    from teachbot import read_audio
    from teachbot.perception.speech import AudioError

    assert len(base_wav()) > 44
    with pytest.raises(AudioError, match="chunk"):
        read_audio(files["wav-fmt-4gb"])


def test_chat_quit_ends_the_session_and_a_folder_is_not_an_image(tmp_path: Path) -> None:
    """A person types /quit (or /exit) to leave, and /show at a folder is told it is a folder;
    nothing after /quit is heard."""
    memory = tmp_path / "m.sqlite"
    done = teachbot(
        "chat",
        "--memory",
        str(memory),
        stdin=f"/show {tmp_path}\nthis is a kettle\n/quit\nforget the kettle\n",
    )
    assert done.returncode == 0, done.stderr
    assert f"teachbot: {tmp_path}: a folder, not an image file" in done.stderr
    replies = [line for line in done.stdout.splitlines() if line.startswith("robot: ")]
    assert replies == ["robot: OK, a kettle. Show it to me."], replies


def test_an_output_file_that_is_a_memory_is_refused(tmp_path: Path) -> None:
    """The outside tester: ``memory export OTHER.sqlite`` and ``scenario --json M.sqlite``
    wrote over another memory, and ``chat --log M.sqlite`` appended JSON into a live one."""
    from teachbot.memory import MemoryStore

    memory, other = tmp_path / "m.sqlite", tmp_path / "other.sqlite"
    for path in (memory, other):
        with MemoryStore.open(path) as store:
            store.learn_one(np.ones(4), "cup")
    before = other.read_bytes()
    for argv in (
        ["memory", "--memory", str(memory), "export", str(other)],
        ["scenario", str(ROOT / "scenarios" / "verify.yaml"), "--json", str(other)],
        ["chat", "--memory", str(memory), "--log", str(other)],
        ["chat", "--memory", str(memory), "--log", f"{memory}-wal"],
    ):
        done = teachbot(*argv, stdin="hello\n")
        assert done.returncode == 2, (argv, done.stderr)
        assert "database file" in done.stderr and len(done.stderr.strip().splitlines()) == 1
    assert other.read_bytes() == before
    with MemoryStore.open(memory) as store:
        assert store.labels() == ["cup"] and store.integrity_check() == "ok"
