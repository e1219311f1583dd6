"""``teachbot wyoming``: the agent as a Wyoming service (Home Assistant's and rhasspy3's voice
pipelines).

Events (wyoming 1.10): ``describe`` -> ``info`` with a ``handle`` program (the dialogue) and
an ``asr`` program when the configured engine recognises speech (whisper, the default, or
pocketsphinx, vosk; not ``text``); ``transcript`` -> ``handled`` with the robot's reply
(``not-handled`` when it has nothing to say); ``transcribe``/``audio-start``/``audio-chunk``/
``audio-stop`` -> ``transcript`` (the pipeline then sends it back for handling, as Home
Assistant does); ``ping`` -> ``pong``; anything else, or a chunk without ``audio-start``, ->
``error`` (a stream refused so, or cut at 120 s, then ends without a transcript). Every
connection talks to one shared agent (:mod:`teachbot.agent.service.shared`).
A client that goes away mid-stream loses only its own buffered audio.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import signal
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from teachbot.agent.config import TeachbotConfig
from teachbot.agent.service.inputs import MAX_AUDIO_SECONDS, ServiceError, check_text
from teachbot.agent.service.shared import SharedAgent
from teachbot.common import __version__

__all__ = ["describe", "handler_factory", "run_wyoming", "start_wyoming"]

log = logging.getLogger(__name__)

_RATE = 16000
_MAX_AUDIO_BYTES = int(MAX_AUDIO_SECONDS * _RATE * 2)


def describe(config: TeachbotConfig) -> Any:
    """The ``info`` this service answers ``describe`` with."""
    from wyoming.info import (
        AsrModel,
        AsrProgram,
        Attribution,
        HandleModel,
        HandleProgram,
        Info,
    )

    language = config.dialogue.language
    ours = Attribution(name="teachbot", url="")
    version = __version__
    handle = HandleProgram(
        name="teachbot",
        attribution=ours,
        installed=True,
        description="teach a robot new objects by pointing, showing and speaking",
        version=version,
        models=[
            HandleModel(
                name="teachbot-dialogue",
                attribution=ours,
                installed=True,
                description="intents teach, query, verify, correct, confirm, deny, forget, list",
                version=version,
                languages=[language],
            )
        ],
    )
    asr: list[Any] = []
    engine = config.speech.asr
    if engine != "text":
        who = {
            "pocketsphinx": Attribution("CMU Sphinx", "https://github.com/cmusphinx/pocketsphinx"),
            "vosk": Attribution("Alpha Cephei", "https://alphacephei.com/vosk"),
            "whisper": Attribution(
                "OpenAI Whisper via faster-whisper", "https://github.com/SYSTRAN/faster-whisper"
            ),
        }.get(engine, ours)
        asr.append(
            AsrProgram(
                name=f"teachbot-{engine}",
                attribution=who,
                installed=True,
                description=f"{engine} with the dialogue's grammar pass",
                version=version,
                models=[
                    AsrModel(
                        name=config.speech.asr_model or f"{engine}-default",
                        attribution=who,
                        installed=True,
                        description=f"the {engine} model teachbot is configured with",
                        version=None,
                        languages=[language],
                    )
                ],
                requires_external_vad=True,
            )
        )
    return Info(asr=asr, handle=[handle])


def handler_factory(service: SharedAgent, info: Any) -> Callable[[Any, Any], Any]:
    """The ``AsyncServer.run`` factory: one handler per connection, all on ``service`` (the
    ``AsyncEventHandler`` subclass is made here, so importing this module stays light)."""
    from wyoming.asr import Transcribe, Transcript
    from wyoming.audio import AudioChunk, AudioChunkConverter, AudioStart, AudioStop
    from wyoming.error import Error
    from wyoming.event import Event, async_read_event
    from wyoming.handle import Handled, NotHandled
    from wyoming.info import Describe
    from wyoming.ping import Ping, Pong
    from wyoming.server import AsyncEventHandler

    def _parsed(kind: Any, event: Event) -> Any:
        """The event as its message; a malformed one (a transcript without ``text``, a chunk
        without ``rate``) is refused with an ``error`` event, not a traceback and silence."""
        try:
            return kind.from_event(event)
        except (KeyError, TypeError, ValueError) as exc:
            problem = f"{exc!r} missing or wrong"
            raise ServiceError(f"malformed {event.type!r} event ({problem})") from None

    def _audio_format(chunk: Any) -> Any:
        """A chunk the converter can take: whole numbers in range (a rate of 0 or a width of
        7 used to end the connection with a traceback on the server)."""
        for field, low, high in (("rate", 1, 384_000), ("width", 1, 4), ("channels", 1, 16)):
            value = getattr(chunk, field)
            if not isinstance(value, int) or isinstance(value, bool) or not low <= value <= high:
                raise ServiceError(
                    f"malformed 'audio-chunk' event ({field} must be a whole number from "
                    f"{low} to {high}, got {value!r})"
                )
        return chunk

    class Handler(AsyncEventHandler):
        def __init__(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
            super().__init__(reader, writer)
            self.converter = AudioChunkConverter(rate=_RATE, width=2, channels=1)
            self.audio: list[bytes] | None = None
            self.size = 0
            # a stream already refused (too long, or begun without audio-start): its other
            # chunks and its audio-stop are dropped, so no stray transcript follows the error
            self.refused = False
            self.language: str | None = None

        async def run(self) -> None:
            """The library's loop, but a line it cannot read (JSON nested too deep, a header
            that is not an object) gets an ``error`` event before the connection closes (its
            framing is lost), instead of a traceback on the server."""
            self._is_running = True
            try:
                while self._is_running:
                    try:
                        event = await async_read_event(self.reader)
                    except (RecursionError, AttributeError, KeyError, TypeError) as exc:
                        problem = f"unreadable event ({type(exc).__name__}); closing"
                        await self.write_event(Error(text=problem, code="ServiceError").event())
                        break
                    if event is None or not await self.handle_event(event):
                        break
            finally:
                await self.disconnect()
                self.writer.close()

        async def handle_event(self, event: Event) -> bool:
            loop = asyncio.get_running_loop()
            try:
                if Describe.is_type(event.type):
                    await self.write_event(info.event())
                elif Ping.is_type(event.type):
                    await self.write_event(Pong(text=_parsed(Ping, event).text).event())
                elif Transcript.is_type(event.type):
                    said = _parsed(Transcript, event).text
                    if said is not None and not isinstance(said, str):
                        raise ServiceError("malformed 'transcript' event (text must be a string)")
                    text = check_text(said or "", "the transcript")
                    if not text.strip():
                        await self.write_event(NotHandled().event())
                        return True
                    turn = await loop.run_in_executor(None, service.say, text)
                    context = {
                        "teachbot": {
                            k: turn[k] for k in ("intent", "label", "answer", "state", "changes")
                        }
                    }
                    reply = turn["reply"]
                    out = Handled(reply, context) if reply else NotHandled(None, context)
                    await self.write_event(out.event())
                elif Transcribe.is_type(event.type):
                    self.language = _parsed(Transcribe, event).language
                    self.audio, self.size = None, 0
                elif AudioStart.is_type(event.type):
                    self.audio, self.size, self.refused = [], 0, False
                elif AudioChunk.is_type(event.type):
                    await self._chunk(_audio_format(_parsed(AudioChunk, event)))
                elif AudioStop.is_type(event.type):
                    await self._stop(loop)
                else:
                    raise ServiceError(
                        f"unknown event {event.type!r}: this service takes describe, ping, "
                        "transcript, transcribe and audio-start/chunk/stop"
                    )
            except ServiceError as exc:
                await self.write_event(Error(text=str(exc), code=type(exc).__name__).event())
            return True

        async def _chunk(self, chunk: Any) -> None:
            if self.refused:
                return
            if self.audio is None:
                self.refused = True
                raise ServiceError("audio-chunk without audio-start: send audio-start first")
            if not service.offers_asr:
                self.audio, self.size, self.refused = None, 0, True
                raise ServiceError("speech.asr is 'text': this service takes transcripts only")
            data = self.converter.convert(chunk).audio
            self.size += len(data)
            if self.size > _MAX_AUDIO_BYTES:
                self.audio, self.size, self.refused = None, 0, True
                raise ServiceError(f"more than {MAX_AUDIO_SECONDS:.0f} s of audio in one stream")
            self.audio.append(data)

        async def _stop(self, loop: asyncio.AbstractEventLoop) -> None:
            if self.refused:  # its error went out already: the stream ends here, silently
                self.refused = False
                return
            if self.audio is None:
                raise ServiceError("audio-stop without audio")
            samples = np.frombuffer(b"".join(self.audio), "<i2")
            self.audio, self.size = None, 0
            utterances = await loop.run_in_executor(None, service.transcribe, samples)
            text = " ".join(u.text for u in utterances if u.text)
            await self.write_event(
                Transcript(
                    text=text, language=self.language or service.config.dialogue.language
                ).event()
            )

        async def disconnect(self) -> None:
            self.audio = None  # a stream cut off mid-way: nothing of it reaches the agent

    return Handler


async def start_wyoming(uri: str, service: SharedAgent) -> tuple[Any, str]:
    """Start a Wyoming TCP or Unix server for ``uri`` on the running loop, talking to the
    set-up ``service`` (``teachbot wyoming`` alone, or beside HTTP in ``teachbot serve
    --wyoming``, where the robot's camera posts frames to the same agent). Returns the server
    (``await server.stop()`` ends it) and the URI it listens on (``tcp://HOST:0`` -> the port)."""
    from wyoming.server import AsyncServer, AsyncTcpServer

    server = AsyncServer.from_uri(uri)
    await server.start(handler_factory(service, describe(service.config)))
    listening = getattr(server, "_server", None) if isinstance(server, AsyncTcpServer) else None
    if listening is not None and listening.sockets:
        host, port = listening.sockets[0].getsockname()[:2]
        uri = f"tcp://{host}:{port}"
    return server, uri


async def run_wyoming(
    uri: str,
    config: TeachbotConfig,
    memory_path: str | Path | None,
    on_ready: Callable[[str], None] | None = None,
    stop: asyncio.Event | None = None,
) -> None:
    """Serve ``uri`` until SIGINT/SIGTERM (or ``stop`` is set); the agent closes on the way out."""
    from wyoming.server import AsyncServer

    loop = asyncio.get_running_loop()
    service = SharedAgent(config, memory_path)
    await loop.run_in_executor(None, service.setup)
    stop = stop or asyncio.Event()
    try:
        if uri.startswith("stdio:"):
            await AsyncServer.from_uri(uri).run(handler_factory(service, describe(config)))
            return
        server, uri = await start_wyoming(uri, service)
        for sig in (signal.SIGINT, signal.SIGTERM):
            with contextlib.suppress(NotImplementedError, RuntimeError, ValueError):
                loop.add_signal_handler(sig, stop.set)
        if on_ready is not None:
            on_ready(uri)
        await stop.wait()
        await server.stop()
    finally:
        await loop.run_in_executor(None, service.close)
