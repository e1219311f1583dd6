"""The Wyoming server's edges of issue 26, over real TCP with the wyoming package's client:
a stream over 120 s is an ``error`` and nothing after it; a chunk without ``audio-start`` and
an unknown event are an ``error`` (they were ignored silently; a stray transcript followed the
too-long stream and put the replies out of step: each test here failed on eade909)."""

from __future__ import annotations

import asyncio
from pathlib import Path

import pytest

pytest.importorskip("wyoming", reason="needs wyoming (pip install -e '.[service]')")

from wyoming.audio import AudioChunk, AudioStart, AudioStop
from wyoming.client import AsyncTcpClient
from wyoming.error import Error
from wyoming.event import Event
from wyoming.handle import Handled
from wyoming.ping import Ping, Pong

from tests.test_wyoming import wyoming_server

FMT = {"rate": 16000, "width": 2, "channels": 1}


async def exchange(host: str, port: int, events: list[Event], want: int) -> list[Event]:
    async with AsyncTcpClient(host, port, read_timeout=60) as client:
        for event in events:
            await client.write_event(event)
        out = []
        for _ in range(want):
            answer = await client.read_event()
            assert answer is not None, "the server closed the connection"
            out.append(answer)
        return out


def test_refused_streams_and_unknown_events_answer_an_error(tmp_path: Path) -> None:
    second = b"\0" * 32000

    async def scenario(host: str, port: int) -> None:
        long = [AudioStart(**FMT).event()]
        long += [AudioChunk(audio=second, **FMT).event() for _ in range(125)]
        long += [AudioStop().event(), Ping(text="after").event()]
        too_long, then = await exchange(host, port, long, want=2)
        assert Error.is_type(too_long.type) and "120 s" in Error.from_event(too_long).text
        assert Pong.is_type(then.type), then  # no stray transcript in between

        orphan = [AudioChunk(audio=second, **FMT).event(), AudioChunk(audio=second, **FMT).event()]
        orphan += [AudioStop().event(), Ping(text="after").event()]
        refused, then = await exchange(host, port, orphan, want=2)
        assert Error.is_type(refused.type) and "audio-start" in Error.from_event(refused).text
        assert Pong.is_type(then.type), then  # one error for the stream, no transcript

        unknown, then = await exchange(
            host, port, [Event(type="bogus-event"), Ping(text="after").event()], want=2
        )
        assert Error.is_type(unknown.type) and "bogus-event" in Error.from_event(unknown).text
        assert Pong.is_type(then.type)

        from wyoming.asr import Transcript

        (hello,) = await exchange(host, port, [Transcript(text="hello").event()], want=1)
        assert Handled.is_type(hello.type)  # the service is in step

    with wyoming_server(tmp_path) as (host, port):
        asyncio.run(scenario(host, port))
