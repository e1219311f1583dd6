"""Sessions: two timestamped streams merged into one agent, recording and replay, live devices.

Most tests drive the loop with scripted sources and a scripted transcriber (fast and exact);
one records a session of real synthesised speech through the real recogniser and replays it.
Frames go through a stand-in for MediaPipe (``see_frame`` -> a "show" of the whole frame) so
that teaching by frame is deterministic; one test runs the real perception on a short video.
"""

from __future__ import annotations

import itertools
import json
import shutil
import subprocess
import sys
import threading
import time
import wave
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
import pytest

from teachbot.agent.cli import main
from teachbot.agent.config import ConfigError, TeachbotConfig, load_config
from teachbot.agent.core import Agent, TurnResult
from teachbot.agent.session import (
    AUDIO_FILE,
    FRAMES_FILE,
    LOG_FILE,
    SESSION_FILE,
    ScriptedSource,
    Session,
    SessionRecorder,
    open_recording,
)
from teachbot.agent.session_log import read_log
from teachbot.perception.events import Interaction, InteractionKind, ObjectView, Utterance
from teachbot.perception.speech import SAMPLE_RATE, SpeechEvent, read_audio
from teachbot.perception.speech.microphone import (
    MicrophoneError,
    MicrophoneSource,
    check_microphone,
)
from teachbot.perception.vision.camera import CameraError, CameraSource

CHUNK = 1600  # 0.1 s


@pytest.fixture
def env(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("TEACHBOT_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    return tmp_path


class SeenFrames(list[float]):
    """The times of the frames perceived; ``speaking``: whether the person was talking."""

    def __init__(self) -> None:
        super().__init__()
        self.speaking: list[bool] = []
        self.streams: list[str | None] = []


@pytest.fixture
def fake_perception(monkeypatch: pytest.MonkeyPatch) -> SeenFrames:
    """``Agent.see_frame`` without MediaPipe: the whole frame is shown. Returns the times."""
    seen = SeenFrames()

    def see_frame(
        self: Agent,
        frame: np.ndarray,
        timestamp: float,
        source: str = "frame",
        speaking: bool = False,
        stream: str | None = None,
    ) -> TurnResult:
        seen.append(timestamp)
        seen.speaking.append(speaking)
        seen.streams.append(stream)
        view = ObjectView(f"frame@{timestamp:.2f}", frame)
        return self.see(Interaction(InteractionKind.SHOW, timestamp, (view,)), speaking=speaking)

    monkeypatch.setattr(Agent, "see_frame", see_frame)
    return seen


class WordTranscriber:
    """A scripted recogniser: a chunk whose first sample is k > 0 is speech of line k; the
    utterance ends (final) with the first silent chunk after it. Times count from the start of
    the audio fed, like the real StreamingTranscriber's."""

    def __init__(self, lines: dict[int, str]) -> None:
        self.lines = lines
        self.fed = 0
        self.speaking: tuple[int, float] | None = None

    def feed(self, chunk: np.ndarray) -> Iterator[SpeechEvent]:
        start = self.fed / SAMPLE_RATE
        self.fed += chunk.size
        code = int(chunk[0]) if chunk.size else 0
        if code > 0 and self.speaking is None:
            self.speaking = (code, start)
        elif code == 0 and self.speaking is not None:
            line, begun = self.speaking
            self.speaking = None
            yield SpeechEvent(Utterance(self.lines[line], begun, start), True, 12.0)

    def flush(self) -> Iterator[SpeechEvent]:
        if self.speaking is not None:
            line, begun = self.speaking
            self.speaking = None
            yield SpeechEvent(Utterance(self.lines[line], begun, self.fed / SAMPLE_RATE), True)


def coded_audio(script: list[tuple[float, int]], seconds: float, start: float = 0.0):
    """0.1 s chunks from ``start``; ``script`` = (time, line code) spans of 0.5 s of speech."""
    for i in range(round(seconds * 10)):
        t = start + i / 10
        code = next((c for s, c in script if s <= t < s + 0.5), 0)
        yield t, np.full(CHUNK, code, np.int16)


def photo(colour: tuple[int, int, int]) -> np.ndarray:
    rng = np.random.default_rng(sum(colour))
    image = np.zeros((60, 80, 3), np.uint8)
    image[:] = colour
    return np.clip(image + rng.integers(-15, 16, image.shape), 0, 255).astype(np.uint8)


def make_agent(env: Path, log: Path | None = None, config: TeachbotConfig | None = None) -> Agent:
    return Agent(config, memory_path=env / "memory.sqlite", log_path=log).setup()


# -- the loop -----------------------------------------------------------------------------


def test_streams_merge_in_time_order_with_session_times(env: Path, fake_perception) -> None:
    """Audio from t=10 s and frames from t=10 s: the teach sees the frame shown before it,
    the utterance times are session times, the query is answered from the later frame."""
    red, blue = photo((200, 30, 30)), photo((30, 30, 200))
    lines = {1: "this is a red mug", 2: "what is this"}
    audio = ScriptedSource(coded_audio([(10.5, 1), (13.0, 2)], 5.0, start=10.0), batch=3)
    frames = ScriptedSource([(10.2, red), (11.8, blue), (12.6, red)])
    turns = []
    with make_agent(env) as agent:
        session = Session(
            agent, audio, frames, transcriber=WordTranscriber(lines), on_turn=turns.append
        )
        summary = session.run()
        assert sorted(agent.memory.labels()) == ["red mug"]
    heard = [t for t in turns if t.event == "utterance"]
    assert [t.heard for t in heard] == ["this is a red mug", "what is this"]
    assert heard[0].time == pytest.approx(11.0) and heard[1].time == pytest.approx(13.5)
    assert heard[1].answer == "red mug" and heard[1].intent == "query"
    assert fake_perception == [10.2, 11.8, 12.6]  # every frame, in order (all under 5 fps)
    # one camera's stream: tracked, with the gesture's persistence (not three stills)
    assert fake_perception.streams == ["camera"] * 3
    assert summary.utterances == 2 and summary.frames_processed == 3
    assert summary.audio_seconds == pytest.approx(5.0)
    assert summary.duration == pytest.approx(14.9 - 10.0)


def test_fps_limit_drops_frames_and_buffers_stay_small(env: Path, fake_perception) -> None:
    frames = ScriptedSource((i / 30, photo((90, 90, 90))) for i in range(90))  # 3 s at 30 fps
    audio = ScriptedSource(coded_audio([], 3.0))
    with make_agent(env) as agent:
        session = Session(agent, audio, frames, fps=4.0, transcriber=WordTranscriber({}))
        summary = session.run()
    assert summary.frames_seen == 90
    assert summary.frames_processed == 12 and summary.frames_dropped == 78
    gaps = np.diff(fake_perception)
    assert gaps.min() >= 0.25 - 1e-6


def test_audio_gap_is_filled_with_silence_and_times_stay_true(env: Path) -> None:
    lines = {1: "what do you know"}
    chunks = [(0.0, np.zeros(CHUNK, np.int16)), (0.1, np.zeros(CHUNK, np.int16))]
    chunks += [(2.0 + i / 10, np.full(CHUNK, 1 if i < 5 else 0, np.int16)) for i in range(8)]
    transcriber = WordTranscriber(lines)
    turns = []
    with make_agent(env) as agent:
        Session(agent, ScriptedSource(chunks), transcriber=transcriber, on_turn=turns.append).run()
    assert transcriber.fed == int(2.8 * SAMPLE_RATE)  # 1.8 s of silence filled in
    assert turns[0].time == pytest.approx(2.5) and turns[0].intent == "list"


def test_timeouts_fire_from_ticks_without_any_input(env: Path) -> None:
    """ "this is a pear" with nothing shown: the robot asks for the object after view_timeout
    even though no further audio event arrives until long after."""
    audio = ScriptedSource(coded_audio([(0.2, 1)], 7.0))
    turns = []
    with make_agent(env) as agent:
        Session(
            agent, audio, transcriber=WordTranscriber({1: "this is a pear"}), on_turn=turns.append
        ).run()
    ticks = [t for t in turns if t.event == "tick"]
    assert ticks and ticks[0].time == pytest.approx(0.7 + 5.0, abs=0.11)
    assert "show" in ticks[0].reply.lower() or "point" in ticks[0].reply.lower()


def test_replies_are_spoken_and_mic_is_gated(env: Path, fake_perception) -> None:
    class Speaker:
        def __init__(self) -> None:
            self.said: list[str] = []
            self.gated = 0

        def say(self, text: str) -> None:
            self.said.append(text)

        def speaking(self) -> bool:
            return bool(self.said)

        def hearing_gate(self, samples: np.ndarray) -> np.ndarray:
            if self.said:  # the robot is talking: the microphone hears silence
                self.gated += 1
                return np.zeros_like(samples)
            return samples

    speaker = Speaker()
    lines = {1: "this is a red mug", 2: "what is this"}
    audio = ScriptedSource(coded_audio([(0.5, 1), (2.0, 2)], 3.0))
    frames = ScriptedSource([(0.2, photo((200, 30, 30)))])
    with make_agent(env) as agent:
        summary = Session(
            agent, audio, frames, speaker=speaker, transcriber=WordTranscriber(lines)
        ).run()
    assert len(speaker.said) == 1 and "red mug" in speaker.said[0]
    assert summary.utterances == 1 and speaker.gated >= 5  # "what is this" was never heard


def test_ctrl_c_ends_cleanly_and_the_memory_keeps_what_it_learned(
    env: Path, fake_perception
) -> None:
    def interrupted() -> Iterator[tuple[float, np.ndarray]]:
        yield from coded_audio([(0.5, 1)], 2.0)
        raise KeyboardInterrupt

    frames = ScriptedSource([(0.2, photo((200, 30, 30)))])
    recorder = SessionRecorder(env / "rec")
    recorder.start(TeachbotConfig(), None, {"audio": "test"}, 5.0)
    agent = make_agent(env, log=recorder.log_path)
    try:
        summary = Session(
            agent,
            ScriptedSource(interrupted()),
            frames,
            transcriber=WordTranscriber({1: "this is a red mug"}),
            recorder=recorder,
        ).run()
    finally:
        agent.close()
    assert summary.interrupted and summary.utterances == 1
    with make_agent(env) as again:
        assert again.memory.labels() == ["red mug"]
    meta = json.loads((env / "rec" / SESSION_FILE).read_text())
    assert meta["ended"] and meta["summary"]["interrupted"] is True
    with wave.open(str(env / "rec" / AUDIO_FILE)) as handle:
        assert handle.getnframes() == 20 * CHUNK


def test_scripted_source_rejects_time_going_back() -> None:
    source = ScriptedSource([(1.0, "a"), (0.5, "b")], name="frames")
    source.poll()
    with pytest.raises(ValueError, match="frames: time goes back"):
        source.poll()


def test_microphone_queue_is_bounded_and_timed_by_samples() -> None:
    mic = MicrophoneSource(clock=lambda: 5.0, max_queue=3)
    for i in range(10):
        mic._callback(np.full((CHUNK, 1), i, np.int16), CHUNK, None, None)
    got = mic.poll()
    assert [int(c[0]) for _, c in got] == [7, 8, 9] and mic.dropped == 7
    assert [round(t, 3) for t, _ in got] == [5.6, 5.7, 5.8]  # 4.9 + 7, 8, 9 chunks
    assert mic.horizon() == pytest.approx(5.9) and mic.poll() == []


def test_camera_thread_keeps_only_the_latest_frame(tmp_path: Path) -> None:
    path = str(tmp_path / "cam.avi")
    writer = cv2.VideoWriter(path, cv2.VideoWriter_fourcc(*"MJPG"), 50, (64, 48))
    for i in range(25):
        writer.write(np.full((48, 64, 3), i * 10, np.uint8))
    writer.release()
    camera = CameraSource(path)  # a video file standing in for a camera, at its 50 fps
    camera.start()
    polled = []
    try:
        for _ in range(200):
            got = camera.poll()
            assert len(got) <= 1
            polled += got
            if camera.finished():
                break
            time.sleep(0.03)
    finally:
        camera.close()
    assert camera.finished() and camera.captured == 25
    assert 3 <= len(polled) < 25  # older frames were replaced, not queued
    assert all(b[0] > a[0] for a, b in itertools.pairwise(polled))


# -- live devices -------------------------------------------------------------------------


def _has_input_device() -> bool:
    try:
        check_microphone(None)
    except MicrophoneError:
        return False
    return True


def test_live_without_camera_or_microphone_is_one_clear_line(env: Path, capsys) -> None:
    if Path("/dev/video0").exists() or _has_input_device():
        pytest.skip("this machine has a camera or a microphone")
    code = main(["live"])
    out, err = capsys.readouterr()
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "no camera" in err and "session.camera" in err and "--no-camera" in err
    assert "no microphone" in err and "session.microphone" in err and "libportaudio2" in err
    code = main(["live", "--no-camera"])
    out, err = capsys.readouterr()
    assert code == 2 and "no microphone" in err and "camera" not in err
    assert not (env / "data").exists()  # nothing was created


def test_microphone_errors_name_the_setting(monkeypatch: pytest.MonkeyPatch) -> None:
    class FakeSD:
        @staticmethod
        def query_devices(device=None, kind=None):
            inputs = [{"name": "USB mic", "max_input_channels": 1, "index": 3}]
            if device is None and kind is None:
                return inputs
            if device in ("USB mic", 3):
                return inputs[0]
            raise ValueError("no such device")

    monkeypatch.setitem(sys.modules, "sounddevice", FakeSD)
    assert check_microphone("USB mic") == 3
    with pytest.raises(MicrophoneError, match=r"no microphone 'desk'.*session.microphone.*USB mic"):
        check_microphone("desk")


def test_camera_errors_name_the_setting(tmp_path: Path) -> None:
    from teachbot.perception.vision.camera import camera_target, open_camera

    assert camera_target("camera:2") == 2 and camera_target("3") == 3
    with pytest.raises(CameraError, match="camera:N"):
        camera_target("camera:front")
    with pytest.raises(CameraError, match=r"no camera: .*nope.mp4 does not exist.*session.camera"):
        open_camera(str(tmp_path / "nope.mp4"))
    (tmp_path / "junk.mp4").write_bytes(b"not a video")
    with pytest.raises(CameraError, match="OpenCV cannot open camera"):
        open_camera(str(tmp_path / "junk.mp4"))


def test_config_keys(tmp_path: Path) -> None:
    good = tmp_path / "good.yaml"
    good.write_text(
        "speech:\n  tts: espeak\n  voice: en-gb\nsession:\n  camera: camera:1\n  microphone: 2\n"
    )
    config = load_config(good)
    assert (config.speech.tts, config.speech.voice) == ("espeak", "en-gb")
    assert (config.session.camera, config.session.microphone) == ("camera:1", 2)
    default = TeachbotConfig()
    assert (default.speech.tts, default.session.camera, default.session.microphone) == (
        "none",
        0,
        None,
    )
    bad = tmp_path / "bad.yaml"
    bad.write_text("speech:\n  tts: festival\n")
    with pytest.raises(ConfigError, match=r"bad.yaml:2: speech.tts: 'festival' is not one of"):
        load_config(bad)


# -- recording and replay (real speech) ---------------------------------------------------


def _say(text: str, path: Path) -> np.ndarray:
    if shutil.which("flite") is None:
        pytest.skip("needs flite (apt install flite)")
    subprocess.run(["flite", "-voice", "rms", "-t", text, "-o", str(path)], check=True)
    return read_audio(path)


def _speech_chunks(tmp: Path, lines: list[str]) -> list[tuple[float, np.ndarray]]:
    parts = [np.zeros(SAMPLE_RATE // 2, np.int16)]
    for i, text in enumerate(lines):
        parts += [_say(text, tmp / f"line{i}.wav"), np.zeros(SAMPLE_RATE, np.int16)]
    audio = np.concatenate(parts)
    return [(i / SAMPLE_RATE, audio[i : i + CHUNK]) for i in range(0, audio.size, CHUNK)]


def _decisions(log: Path) -> list[tuple]:
    return [
        (
            r["type"],
            (r.get("utterance") or {}).get("text"),
            tuple((d["action"], d["answer"], d["to"]) for d in r["decisions"]),
        )
        for r in read_log(log)
        if r["type"] != "session"
    ]


def test_record_then_replay_gives_the_same_session(env: Path, fake_perception, capsys) -> None:
    chunks = _speech_chunks(env, ["this is a temple", "what is it"])
    temple = photo((150, 110, 60))
    frames = [(0.3, temple), (0.35, temple), (2.4, temple)]  # 0.35: dropped by the fps limit
    folder = env / "rec"
    recorder = SessionRecorder(folder)
    # what is compared is the recording and its replay, not the doubt rule: a name flite's
    # voice gives at whisper's 0.9 is asked back by the fitted name score (docs/speech.md)
    base = TeachbotConfig()
    config = replace(base, dialogue=replace(base.dialogue, confirm_name_below=0.0))
    recorder.snapshot_memory(env / "memory.sqlite")
    recorder.start(config, None, {"audio": "scripted", "video": "scripted"}, 5.0)
    turns = []
    with make_agent(env, log=recorder.log_path, config=config) as agent:
        summary = Session(
            agent,
            ScriptedSource(chunks, batch=2),
            ScriptedSource(frames),
            recorder=recorder,
            on_turn=turns.append,
        ).run()
    heard = [(t.heard, t.intent, t.answer) for t in turns if t.event == "utterance"]
    assert heard == [("this is a temple", "teach", None), ("what is it", "query", "temple")]
    assert summary.frames_processed == 2 and summary.frames_dropped == 1
    recording = open_recording(folder)
    assert recording.audio is not None and recording.frames and recording.memory_start is None
    assert read_audio(folder / AUDIO_FILE).size == sum(c.size for _, c in chunks)
    assert len((folder / FRAMES_FILE).read_text().splitlines()) == 3  # header + 2 frames

    fake_perception.clear()
    code = main(["replay", str(folder), "--json", "--record", str(env / "again")])
    out, err = capsys.readouterr()
    assert code == 0, err
    replayed = [json.loads(line) for line in out.splitlines()]
    assert [(r["heard"], r["intent"], r["answer"]) for r in replayed] == heard
    assert [r["reply"] for r in replayed] == [t.reply for t in turns]
    assert fake_perception == [0.3, 2.4]
    assert _decisions(env / "again" / LOG_FILE) == _decisions(folder / LOG_FILE)
    assert json.loads((env / "again" / SESSION_FILE).read_text())["sources"]["replay"]


def test_replay_files_through_real_perception(env: Path, capsys) -> None:
    """--audio and --video together, MediaPipe for real on a short clip with nobody in it."""
    chunks = _speech_chunks(env, ["this is a temple"])
    wav = env / "a.wav"
    with wave.open(str(wav), "wb") as handle:
        handle.setnchannels(1)
        handle.setsampwidth(2)
        handle.setframerate(SAMPLE_RATE)
        handle.writeframes(np.concatenate([c for _, c in chunks]).tobytes())
    video = str(env / "v.avi")
    writer = cv2.VideoWriter(video, cv2.VideoWriter_fourcc(*"MJPG"), 10, (160, 120))
    for _ in range(10):
        writer.write(np.full((120, 160, 3), 128, np.uint8))
    writer.release()
    code = main(["replay", "--audio", str(wav), "--video", video, "--fps", "2"])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert 'heard "this is a temple" [teach: temple]' in out
    assert "2 frames processed (8 dropped)" in out


@pytest.mark.parametrize(
    "argv, message",
    [
        (["replay"], "needs a recorded session folder"),
        (["replay", "{tmp}", "--audio", "x.wav"], "not both"),
        (["replay", "{tmp}"], "not a recorded session"),
        (["replay", "--audio", "{tmp}/missing.wav"], "no such audio file"),
        (["replay", "--video", "{tmp}/missing.mp4"], "no such video file"),
        (["replay", "--audio", "{tmp}/text.wav"], "not a PCM WAV"),
        (["replay", "--audio", "{tmp}/ok.wav", "--fps", "0"], "--fps must be positive"),
        (["replay", "--audio", "{tmp}/ok.wav", "--record", "{tmp}/rec"], "already holds"),
        (["--config", "{tmp}/text.yaml", "replay", "--audio", "{tmp}/ok.wav"], "speech.asr"),
    ],
)
def test_replay_bad_input_exit_2_one_line(env: Path, capsys, argv: list[str], message: str) -> None:
    (env / "text.wav").write_text("I am not audio")
    with wave.open(str(env / "ok.wav"), "wb") as handle:
        handle.setnchannels(1)
        handle.setsampwidth(2)
        handle.setframerate(SAMPLE_RATE)
        handle.writeframes(np.zeros(1600, np.int16).tobytes())
    (env / "rec").mkdir()
    (env / "rec" / SESSION_FILE).write_text("{}")
    (env / "text.yaml").write_text("speech:\n  asr: text\n")
    code = main([a.format(tmp=env) for a in argv])
    out, err = capsys.readouterr()
    assert code == 2, (out, err)
    assert len(err.strip().splitlines()) == 1 and message in err, err
    assert "Traceback" not in err


def test_turn_result_type_is_what_the_session_returns(env: Path) -> None:
    with make_agent(env) as agent:
        session = Session(agent, transcriber=WordTranscriber({1: "what do you know"}))
        results = session.feed_audio(0.0, np.full(CHUNK, 1, np.int16))
        results += session.feed_audio(0.1, np.zeros(CHUNK, np.int16))
    assert len(results) == 1 and isinstance(results[0], TurnResult)
    assert results[0].parse is not None and str(results[0].parse.intent) == "list"


def test_a_bad_stamp_is_refused_and_leaves_the_session_working(env: Path) -> None:
    """A negative stamp was kept before it was checked, and every later call failed on it (the
    outside tester); a stereo chunk was a plain ValueError, not a TeachbotError."""
    from teachbot.common import TeachbotError

    with make_agent(env) as agent:
        session = Session(agent, transcriber=WordTranscriber({1: "what do you know"}))
        for bad in (-10.0, float("nan")):
            with pytest.raises(TeachbotError, match="event time"):
                session.feed_audio(bad, np.zeros(CHUNK, np.int16))
        with pytest.raises(TeachbotError, match="mono"):
            session.feed_audio(0.0, np.zeros((CHUNK, 2), np.int16))
        results = session.feed_audio(0.0, np.full(CHUNK, 1, np.int16))
        results += session.feed_audio(0.1, np.zeros(CHUNK, np.int16))
    assert [str(r.parse.intent) for r in results if r.parse is not None] == ["list"]


def test_live_loop_with_device_threads_and_a_real_clock(env: Path, fake_perception) -> None:
    """The live path without hardware: a microphone whose callback runs in a thread (as
    PortAudio's does) and a camera thread on a video file; stop() ends the loop cleanly."""
    start = time.monotonic()

    def clock() -> float:
        return time.monotonic() - start

    class ThreadMic(MicrophoneSource):
        def start(self) -> None:
            def run() -> None:
                for i in range(14):
                    code = 1 if 3 <= i < 8 else 0
                    self._callback(np.full((CHUNK, 1), code, np.int16), CHUNK, None, None)
                    time.sleep(0.1)

            threading.Thread(target=run, daemon=True).start()

    path = str(env / "cam.avi")
    writer = cv2.VideoWriter(path, cv2.VideoWriter_fourcc(*"MJPG"), 20, (64, 48))
    for _ in range(40):
        writer.write(np.full((48, 64, 3), (30, 30, 200), np.uint8))
    writer.release()
    turns = []
    with make_agent(env) as agent:
        session = Session(
            agent,
            ThreadMic(clock=clock),
            CameraSource(path, clock=clock),
            fps=5.0,
            transcriber=WordTranscriber({1: "this is a red mug"}),
            on_turn=turns.append,
        )
        threading.Timer(1.8, session.stop).start()
        summary = session.run()
        assert agent.memory.labels() == ["red mug"]  # taught from a camera frame
    assert not summary.interrupted and summary.utterances == 1
    # Loose bounds: a real clock on a loaded CI machine (these are not timing tests).
    assert 1 <= summary.frames_processed <= 10 and clock() < 6.0
    assert turns[0].heard == "this is a red mug" and 0.7 < turns[0].time < 3.0


def test_microphone_falls_back_to_the_device_rate_and_resamples(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    opened: list[int] = []

    class Stream:
        def __init__(self, samplerate: int, callback, **kwargs) -> None:
            if samplerate != 48000:
                raise ValueError("Invalid sample rate")
            opened.append(kwargs["blocksize"])
            self.callback = callback

        def start(self) -> None:
            self.callback(np.ones((4800, 1), np.int16) * 1000, 4800, None, None)

        def stop(self) -> None:
            opened.append(-1)

        def close(self) -> None:
            return None

    class FakeSD:
        InputStream = Stream

        @staticmethod
        def query_devices(device=None, kind=None):
            info = {"name": "hw mic", "max_input_channels": 2, "default_samplerate": 48000.0}
            return [info] if device is None and kind is None else info

    monkeypatch.setitem(sys.modules, "sounddevice", FakeSD)
    mic = MicrophoneSource(clock=lambda: 1.0)
    mic.start()
    ((stamp, chunk),) = mic.poll()
    assert opened == [4800] and mic.rate == 48000
    assert stamp == pytest.approx(0.9) and chunk.size == CHUNK and abs(int(chunk[800]) - 1000) < 50
    mic.close()
    assert opened[-1] == -1


def test_frames_carry_the_persons_voice_activity(env: Path, fake_perception: SeenFrames) -> None:
    """A frame seen while the transcriber hears speech is a gesture made mid-sentence: the
    session says so, so that the words that follow claim it (the dialogue's pending rules)."""

    class Talking(WordTranscriber):
        in_speech = True

    with make_agent(env) as agent:
        quiet = Session(agent, None, None, transcriber=WordTranscriber({}))
        quiet.feed_frame(1.0, photo((200, 30, 30)))
        talking = Session(agent, None, None, transcriber=Talking({}))
        talking.feed_frame(1.0, photo((200, 30, 30)))
    assert fake_perception.speaking == [False, True]
