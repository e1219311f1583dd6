"""``teachbot wyoming``: the wyoming package's own client against the real server over TCP."""

from __future__ import annotations

import asyncio
import json
import os
import shutil
import signal
import subprocess
import sys
import wave
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("wyoming", reason="needs wyoming (pip install -e '.[service]')")

from wyoming.asr import Transcribe, Transcript
from wyoming.audio import AudioChunk, AudioStart, AudioStop
from wyoming.client import AsyncTcpClient
from wyoming.error import Error
from wyoming.event import Event
from wyoming.handle import Handled, NotHandled
from wyoming.info import Describe, Info
from wyoming.ping import Ping, Pong

ROOT = Path(__file__).resolve().parents[1]


@contextmanager
def wyoming_server(tmp_path: Path, *extra: str) -> Iterator[tuple[str, int]]:
    """``teachbot wyoming --uri tcp://127.0.0.1:0`` as a child process; (host, port)."""
    env = {
        **os.environ,
        "TEACHBOT_CACHE_DIR": str(tmp_path / "cache"),
        "XDG_DATA_HOME": str(tmp_path / "data"),
    }
    proc = subprocess.Popen(
        [sys.executable, "-m", "teachbot", *extra, "wyoming", "--uri", "tcp://127.0.0.1:0",
         "--memory", str(tmp_path / "memory.sqlite")],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=ROOT, env=env,
    )  # fmt: skip
    try:
        assert proc.stdout is not None
        line = proc.stdout.readline()
        assert line, f"teachbot wyoming exited with {proc.poll()}"
        uri = json.loads(line)["uri"]
        host, port = uri.removeprefix("tcp://").rsplit(":", 1)
        yield host, int(port)
    finally:
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(30) == 0


async def ask(host: str, port: int, *events: Event, want: int = 1) -> list[Event]:
    async with AsyncTcpClient(host, port, read_timeout=60) as client:
        for event in events:
            await client.write_event(event)
        answers = []
        for _ in range(want):
            answer = await client.read_event()
            assert answer is not None, "the server closed the connection"
            answers.append(answer)
        return answers


def speech(text: str, tmp_path: Path) -> tuple[bytes, int, int]:
    """Real TTS speech: (PCM, rate, channels)."""
    wav = tmp_path / "said.wav"
    if shutil.which("flite"):
        subprocess.run(["flite", "-voice", "slt", "-t", text, "-o", str(wav)], check=True)
    elif shutil.which("espeak-ng"):
        subprocess.run(["espeak-ng", "-w", str(wav), text], check=True)
    else:
        pytest.skip("needs flite or espeak-ng (apt install flite espeak-ng)")
    with wave.open(str(wav), "rb") as handle:
        assert handle.getsampwidth() == 2
        return handle.readframes(handle.getnframes()), handle.getframerate(), handle.getnchannels()


def audio_events(pcm: bytes, rate: int, channels: int, chunk: int = 2048) -> list[Event]:
    fmt = {"rate": rate, "width": 2, "channels": channels}
    out = [Transcribe(language="en").event(), AudioStart(**fmt).event()]
    out += [AudioChunk(audio=pcm[i : i + chunk], **fmt).event() for i in range(0, len(pcm), chunk)]
    return [*out, AudioStop().event()]


def test_describe_transcript_and_audio(tmp_path: Path) -> None:
    pytest.importorskip("pocketsphinx", reason="needs pocketsphinx")
    pcm, rate, channels = speech("what do you know", tmp_path)

    async def scenario(host: str, port: int) -> None:
        (info_event,) = await ask(host, port, Describe().event())
        assert Info.is_type(info_event.type)
        info = Info.from_event(info_event)
        assert [p.name for p in info.handle] == ["teachbot"]
        assert info.handle[0].models[0].languages == ["en"]
        assert [p.name for p in info.asr] == ["teachbot-whisper"]

        (pong,) = await ask(host, port, Ping(text="hi").event())
        assert Pong.is_type(pong.type) and pong.data["text"] == "hi"

        (said,) = await ask(host, port, Transcript(text="hello").event())
        assert Handled.is_type(said.type) and Handled.from_event(said).text
        # a teach with no object in view: the robot asks to see it and waits for it
        (waits,) = await ask(host, port, Transcript(text="this is a cup").event())
        assert Handled.is_type(waits.type), waits
        assert "cup" in (Handled.from_event(waits).text or "")
        assert waits.data["context"]["teachbot"]["state"] == "awaiting_view"
        (empty,) = await ask(host, port, Transcript(text="   ").event())
        assert NotHandled.is_type(empty.type)

        (heard,) = await ask(host, port, *audio_events(pcm, rate, channels))
        assert Transcript.is_type(heard.type)
        text = Transcript.from_event(heard).text
        assert "know" in text, text
        (listed,) = await ask(host, port, Transcript(text=text).event())
        handled = Handled.from_event(listed)
        assert Handled.is_type(listed.type) and "know" in (handled.text or "")
        assert listed.data["context"]["teachbot"]["intent"] == "list"

    with wyoming_server(tmp_path) as (host, port):
        asyncio.run(scenario(host, port))


def test_a_client_that_disconnects_mid_stream(tmp_path: Path) -> None:
    pytest.importorskip("pocketsphinx", reason="needs pocketsphinx")
    pcm, rate, channels = speech("what do you know", tmp_path)
    events = audio_events(pcm, rate, channels)

    async def scenario(host: str, port: int) -> None:
        for cut in (3, len(events) // 2, len(events) - 1):
            client = AsyncTcpClient(host, port)
            await client.connect()
            for event in events[:cut]:
                await client.write_event(event)
            await client.disconnect()  # gone before audio-stop
        # a raw socket closed mid-way through one event's payload
        _reader, writer = await asyncio.open_connection(host, port)
        writer.write(b'{"type": "audio-chunk", "data": {"rate": 16000, "width": 2, "channels": 1},'
                     b' "payload_length": 32000}\n' + b"\0" * 1000)  # fmt: skip
        await writer.drain()
        writer.close()
        await writer.wait_closed()
        # the service is unharmed: the next stream is transcribed, the dialogue answers
        (heard,) = await ask(host, port, *events)
        assert "know" in Transcript.from_event(heard).text
        (info,) = await ask(host, port, Describe().event())
        assert Info.is_type(info.type)
        (hello,) = await ask(host, port, Transcript(text="hello").event())
        assert Handled.is_type(hello.type)

    with wyoming_server(tmp_path) as (host, port):
        asyncio.run(scenario(host, port))


def test_a_malformed_event_gets_an_error(tmp_path: Path) -> None:
    """A transcript event without ``text`` (the outside tester) got no answer and a
    ``KeyError`` traceback on the server; now an ``error`` event, and the service goes on."""

    async def scenario(host: str, port: int) -> None:
        (refused,) = await ask(host, port, Event(type="transcript", data={}))
        assert Error.is_type(refused.type), refused
        assert "malformed" in Error.from_event(refused).text
        (hello,) = await ask(host, port, Transcript(text="hello").event())
        assert Handled.is_type(hello.type)

    with wyoming_server(tmp_path) as (host, port):
        asyncio.run(scenario(host, port))


def test_wrong_field_types_and_unreadable_lines_get_an_error(tmp_path: Path) -> None:
    """The sixth session's outside tester: a chunk at rate 0 or width 7, a transcript whose
    text is a list, and a line of JSON nested 5,000 deep each ended the connection with a
    traceback on the server and no answer. Now each gets an ``error`` event."""

    async def scenario(host: str, port: int) -> None:
        start = AudioStart(16000, 2, 1).event()
        for fields in ({"rate": 0}, {"width": 7}, {"channels": 0}, {"rate": "fast"}):
            chunk = {"rate": 16000, "width": 2, "channels": 1, **fields}
            bad = Event(type="audio-chunk", data=chunk, payload=b"\0\0" * 160)
            (refused,) = await ask(host, port, start, bad)
            assert Error.is_type(refused.type), (fields, refused)
            assert "audio-chunk" in Error.from_event(refused).text
        (refused,) = await ask(host, port, Event(type="transcript", data={"text": [["x"]]}))
        assert Error.is_type(refused.type) and "string" in Error.from_event(refused).text
        reader, writer = await asyncio.open_connection(host, port)
        writer.write(b"[" * 5_000 + b"\n")  # under the reader's 64 KiB line limit
        await writer.drain()
        line = await asyncio.wait_for(reader.readline(), 30)
        assert json.loads(line)["type"] == "error", line
        writer.close()
        (hello,) = await ask(host, port, Transcript(text="hello").event())
        assert Handled.is_type(hello.type)

    with wyoming_server(tmp_path) as (host, port):
        asyncio.run(scenario(host, port))


def test_a_text_only_config_offers_no_asr(tmp_path: Path) -> None:
    config = tmp_path / "text.yaml"
    config.write_text("speech:\n  asr: text\n", encoding="utf-8")

    async def scenario(host: str, port: int) -> None:
        (info_event,) = await ask(host, port, Describe().event())
        info = Info.from_event(info_event)
        assert info.asr == [] and [p.name for p in info.handle] == ["teachbot"]
        chunk = AudioChunk(rate=16000, width=2, channels=1, audio=np.zeros(1600, "<i2").tobytes())
        (refused,) = await ask(host, port, AudioStart(16000, 2, 1).event(), chunk.event())
        assert Error.is_type(refused.type) and "text" in Error.from_event(refused).text

    with wyoming_server(tmp_path, "--config", str(config)) as (host, port):
        asyncio.run(scenario(host, port))


def test_cli_bad_uri_is_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from teachbot.agent.cli import main

    for uri in ("http://127.0.0.1:10700", "tcp://127.0.0.1", "nonsense"):
        assert main(["wyoming", "--uri", uri, "--memory", str(tmp_path / "m.sqlite")]) == 2
        assert len(capsys.readouterr().err.strip().splitlines()) == 1
    assert not (tmp_path / "m.sqlite").exists()
