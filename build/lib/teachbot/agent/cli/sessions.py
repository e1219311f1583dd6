"""``teachbot replay``, ``live`` and ``demo``: whole teaching sessions."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from teachbot.agent.cli.common import UsageError, memory_path, print_json
from teachbot.agent.config import TeachbotConfig
from teachbot.agent.voice import TTS_ENGINES
from teachbot.perception.events import Interaction, Utterance


def _turn_printer(args: argparse.Namespace) -> Any:
    def show(turn: Any) -> None:
        if args.json:
            print_json(
                {
                    "time": round(turn.time, 3),
                    "event": turn.event,
                    "heard": turn.heard,
                    "intent": turn.intent,
                    "label": turn.label,
                    "reply": turn.reply,
                    "answer": turn.answer,
                    "state": turn.state,
                    "latency_ms": None if turn.latency_ms is None else round(turn.latency_ms, 1),
                }
            )
        else:
            print(turn.line())
        sys.stdout.flush()

    return show


def _check_fps(fps: float) -> float:
    if not fps > 0:
        raise UsageError(f"--fps must be positive, got {fps}")
    return fps


def _run_session(
    args: argparse.Namespace,
    config: TeachbotConfig,
    audio: Any,
    frames: Any,
    memory_path: Path | str,
    sources: dict[str, str | None],
    live: bool,
) -> Any:
    """One session through a fresh agent; the recorder (``--record``) and the speaker are
    closed whatever happens."""
    from teachbot.agent.core import Agent
    from teachbot.agent.session import Session, SessionRecorder
    from teachbot.agent.voice import make_speaker

    recorder = SessionRecorder(args.record) if args.record else None
    if recorder is not None:
        recorder.snapshot_memory(memory_path if isinstance(memory_path, Path) else None)
        recorder.start(config, args.config, sources, args.fps)
    speaker = make_speaker(args.tts or config.speech.tts, config.speech.voice)
    speaker.setup()
    agent = Agent(config, memory_path=memory_path, log_path=recorder.log_path if recorder else None)
    try:
        agent.setup()
        session = Session(
            agent,
            audio,
            frames,
            speaker=speaker,
            fps=args.fps,
            gate_audio=live,
            recorder=recorder,
            on_turn=_turn_printer(args),
        )
        summary = session.run()
    finally:
        agent.close()
        speaker.close()
        if recorder is not None and recorder.meta.get("ended") is None:
            recorder.close()
    if not args.json:
        print(
            f"session: {summary.utterances} utterances, {summary.frames_processed} frames "
            f"processed ({summary.frames_dropped} dropped), {summary.duration:.1f} s"
            + (", interrupted" if summary.interrupted else "")
            + (f", recorded in {args.record}" if args.record else "")
        )
    return summary


def _cmd_replay(args: argparse.Namespace, config: TeachbotConfig) -> int:
    """Files (or a recorded folder) through a fresh agent, as fast as it goes. The memory is a
    temporary one (a recorded folder's: a copy of the memory as the session found it) unless
    --memory names one."""
    import shutil
    import tempfile

    from teachbot.agent.session import ScriptedSource, open_recording
    from teachbot.perception.speech import read_audio
    from teachbot.perception.speech.microphone import wav_chunks
    from teachbot.perception.vision.camera import video_frames

    if args.log is not None:
        if args.folder or args.audio or args.video:
            raise UsageError("replay takes a session log, a recorded folder or --audio/--video")
        return _replay_log(args, config)
    if args.fps is not None:
        _check_fps(args.fps)
    if args.folder and (args.audio or args.video):
        raise UsageError("replay takes a recorded folder or --audio/--video, not both")
    if not args.folder and not (args.audio or args.video):
        raise UsageError("replay needs a recorded session folder, or --audio and/or --video")
    with tempfile.TemporaryDirectory(prefix="teachbot-replay-") as tmp:
        memory = Path(args.memory).expanduser() if args.memory else Path(tmp) / "memory.sqlite"
        if args.folder:
            recording = open_recording(args.folder)
            if not args.config:
                from dataclasses import replace

                # the recorded session's own log is never appended to
                config = replace(
                    recording.config, session=replace(recording.config.session, log=None)
                )
            if recording.memory_start is not None and not args.memory:
                shutil.copyfile(recording.memory_start, memory)
            if args.fps is None:
                args.fps = recording.fps
            audio, frames = recording.sources()
            sources: dict[str, str | None] = {"replay": str(Path(args.folder).resolve())}
        else:
            audio = frames = None
            if args.audio:
                read_audio(args.audio)  # a bad file fails before anything starts
                audio = ScriptedSource(wav_chunks(args.audio), name=args.audio)
            if args.video:
                from teachbot.perception.vision.frames import read_frames

                next(iter(read_frames(args.video, max_frames=1)))  # likewise
                frames = ScriptedSource(video_frames(args.video), name=args.video)
            sources = {"audio": args.audio, "video": args.video}
        args.fps = _check_fps(args.fps if args.fps is not None else 5.0)
        summary = _run_session(args, config, audio, frames, memory, sources, live=False)
    return 130 if summary.interrupted else 0


def _replay_log(args: argparse.Namespace, config: TeachbotConfig) -> int:
    """A session log's words and views, at their times, through a fresh agent (the views are
    read again from the files the log names): how a new version of the robot would have
    answered the same session."""
    import tempfile
    import time
    from dataclasses import replace

    from teachbot.agent.core import Agent
    from teachbot.agent.session.driver import TurnDriver
    from teachbot.agent.session_log import read_events

    events = read_events(args.log)  # a bad log is one line and exit 2, before anything runs
    config = replace(config, session=replace(config.session, log=None))
    with tempfile.TemporaryDirectory(prefix="teachbot-replay-") as tmp:
        memory = Path(args.memory).expanduser() if args.memory else Path(tmp) / "memory.sqlite"
        with Agent(config, memory_path=memory, log_path=args.record) as agent:
            driver = TurnDriver(agent)
            for event in events:
                t0 = time.perf_counter()
                if isinstance(event, float):
                    result = driver.tick(event)
                elif isinstance(event, Interaction):
                    result = driver.see(event)
                else:
                    result = driver.hear(event)
                if result is None or not (result.decisions or result.event == "utterance"):
                    continue
                heard = event.text if isinstance(event, Utterance) else None
                out = result.to_dict(agent.state)
                if args.json:
                    keys = ("intent", "label", "reply", "answer", "state")
                    print_json(
                        {
                            "time": out["time"],
                            "event": out["event"],
                            "heard": heard,
                            **{k: out[k] for k in keys},
                            "latency_ms": round((time.perf_counter() - t0) * 1e3, 1),
                        }
                    )
                else:
                    said = f"{heard!r} -> " if heard is not None else ""
                    print(f"{out['time']:8.2f}  {said}{out['reply'] or '(nothing said)'}")
                sys.stdout.flush()
    return 0


def _cmd_live(args: argparse.Namespace, config: TeachbotConfig) -> int:
    """Camera and microphone; both are checked before anything starts, and a missing one is
    one error line that names what to configure. Ctrl-C is the normal end (exit 0)."""
    import time

    from teachbot.agent.session import SessionError
    from teachbot.perception.speech.microphone import (
        MicrophoneError,
        MicrophoneSource,
        check_microphone,
    )
    from teachbot.perception.vision.camera import CameraError, CameraSource, open_camera

    args.fps = _check_fps(args.fps if args.fps is not None else 5.0)
    sc = config.session
    camera = args.camera if args.camera is not None else sc.camera
    microphone = args.microphone if args.microphone is not None else sc.microphone
    if isinstance(microphone, str) and microphone.isdigit():
        microphone = int(microphone)
    problems = []
    opened = None
    if not args.no_camera:
        try:
            opened = open_camera(camera)
        except CameraError as exc:
            problems.append(str(exc))
    try:
        check_microphone(microphone)
    except MicrophoneError as exc:
        problems.append(str(exc))
    if problems:
        if opened is not None:
            opened[0].release()
        raise SessionError("; ".join(problems))
    start = time.monotonic()

    def clock() -> float:
        return time.monotonic() - start

    audio = MicrophoneSource(microphone, clock=clock)
    frames = CameraSource(camera, clock=clock, opened=opened) if opened is not None else None
    memory = memory_path(args, config)
    sources: dict[str, str | None] = {
        "microphone": str(microphone) if microphone is not None else "default",
        "camera": None if frames is None else str(camera),
    }
    _run_session(args, config, audio, frames, memory, sources, live=True)
    return 0


def _cmd_demo(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from teachbot.agent.harness.demo import DEFAULT_VOICE, dataset_objects, run_demo

    objects = dataset_objects(args.dataset) if args.dataset else None

    def show(turn: Any) -> None:
        if args.json:
            print_json(turn.as_dict())
        else:
            shown = f"   [shows the {turn.shown}]" if turn.shown else ""
            heard = f'"{turn.heard}"' if turn.heard is not None else "(nothing)"
            meant = f"{turn.intent}" + (f" {turn.label}" if turn.label else "")
            ms = f"  ({turn.latency_ms:.0f} ms)" if turn.latency_ms is not None else ""
            print(f'{turn.time:6.1f} s  said:  "{turn.said}"{shown}')
            print(f"          heard: {heard} -> {meant}{'' if turn.understood else '  (misheard)'}")
            print(f"          robot: {turn.reply or '(no reply)'}{ms}")
        sys.stdout.flush()

    report = run_demo(
        config,
        voice=args.voice or DEFAULT_VOICE,
        objects=objects,
        memory=args.memory,
        tts=args.tts,
        out=args.out,
        on_turn=show,
    )
    if args.json:
        print_json({"summary": report.as_dict()})
    else:
        print("summary (" + report.voice + "; objects: " + "; ".join(report.objects) + ")")
        for line in report.summary_lines():
            print(f"  {line}")
    return 0


def register(sub: Any) -> None:
    """Add this family's sub-commands."""
    for name, text in (
        ("replay", "a recorded session folder, or WAV and video files, through the agent"),
        ("live", "camera and microphone: the robot's teaching session (Ctrl-C ends it)"),
    ):
        p = sub.add_parser(name, help=text)
        if name == "replay":
            p.add_argument("folder", nargs="?", help="a folder written by --record")
            p.add_argument("--audio", help="a WAV file (any rate and channels)")
            p.add_argument("--video", help="a video file")
            p.add_argument(
                "--log",
                help="a session log (chat, scenario, serve --log): its words and views at "
                "their times through a fresh agent (--record FILE writes the new log)",
            )
        else:
            p.add_argument("--no-camera", action="store_true", help="speech only")
            p.add_argument("--camera", help="camera index, camera:N or path (session.camera)")
            p.add_argument("--microphone", help="input device name or index (session.microphone)")
        p.add_argument(
            "--memory",
            help="the memory file"
            + (" (default: a temporary one)" if name == "replay" else " (default from the config)"),
        )
        p.add_argument("--record", help="save audio, frames and the log here for replay")
        p.add_argument("--fps", type=float, help="frames perceived per second (default 5)")
        p.add_argument("--tts", choices=TTS_ENGINES, help="spoken replies (speech.tts)")
        p.add_argument("--json", action="store_true", help="one JSON line per turn")
        p.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
        p.set_defaults(handler=_cmd_replay if name == "replay" else _cmd_live)

    de = sub.add_parser("demo", help="a whole teaching session from synthesised speech and photos")
    de.add_argument("--voice", default=None, help="the person's TTS: flite:rms (default), ...")
    de.add_argument("--dataset", help="a manifest dataset folder instead of the bundled photos")
    de.add_argument("--memory", help="the memory file (default: a temporary one)")
    de.add_argument("--tts", choices=TTS_ENGINES, help="spoken replies (speech.tts)")
    de.add_argument("--out", help="write the synthesised inputs, reply WAVs and the log here")
    de.add_argument("--json", action="store_true", help="JSON lines instead of the printout")
    de.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    de.set_defaults(handler=_cmd_demo)
