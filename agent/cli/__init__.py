"""The ``teachbot`` command line (also ``python -m agent``).

Exit status: 0 on success, 2 on bad input with one line on stderr (never a traceback),
130 when interrupted. Commands print JSON (one object per line) where DESIGN.md says so.
"""

from __future__ import annotations

import argparse
import json
import os
import sqlite3
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from agent.config import ConfigError, TeachbotConfig, default_cache_dir, load_config
from memory.errors import TeachbotError

__all__ = ["main"]


class UsageError(TeachbotError, ValueError):
    """Bad command-line input."""


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error as one line and exit status 2."""

    def error(self, message: str) -> NoReturn:
        raise UsageError(f"{self.prog}: {message}")


def _print_json(obj: Any) -> None:
    sys.stdout.write(json.dumps(obj, ensure_ascii=False) + "\n")


# -- eval -----------------------------------------------------------------------------------


def _parse_cap(text: str) -> int | None:
    if text.lower() == "none":
        return None
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"cap must be a positive integer or none, got {text!r}")
    return int(text)


def _parse_fractions(text: str) -> tuple[float, ...]:
    try:
        values = tuple(float(part) for part in text.split(",") if part.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"fractions must be numbers, got {text!r}") from None
    if not values or any(not 0.0 < v <= 1.0 for v in values):
        raise argparse.ArgumentTypeError("fractions must be in (0, 1]")
    return values


def _cmd_eval(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from agent.evaluate import EvalSettings, evaluate, format_table
    from memory.evaluation.dataset import load_manifest
    from memory.evaluation.protocol import DEFAULT_FRACTIONS, plot_report
    from memory.learners import LEARNERS

    methods = (
        tuple(m.strip() for m in args.methods.split(",") if m.strip())
        if args.methods
        else tuple(LEARNERS)
    )
    settings = EvalSettings(
        descriptor=args.descriptor,
        methods=methods,
        patches=args.patches,
        cap=args.cap,
        n=args.n,
        k=args.k,
        distance=args.distance,
        seed=args.seed,
        fractions=args.fractions or DEFAULT_FRACTIONS,
        jobs=args.jobs,
        skip_incompatible=not args.methods,
    )
    for output in (args.json, args.plot):
        if output and output != "-":
            folder = Path(output).expanduser().resolve().parent
            if not folder.is_dir() or not os.access(folder, os.W_OK):
                raise UsageError(f"{output}: cannot write there (no such folder or no permission)")
    dataset = load_manifest(args.dataset)
    cache = (
        None
        if args.no_cache or not config.descriptor.cache
        else (default_cache_dir() / "descriptors.sqlite")
    )
    report = evaluate(dataset, settings, cache, progress=not args.no_progress)
    print(format_table(report))
    if args.json:
        if args.json == "-":
            _print_json(report)
        else:
            Path(args.json).write_text(json.dumps(report, indent=1) + "\n", encoding="utf-8")
    if args.plot:
        plot_report(report, args.plot)
    return 0


# -- memory ---------------------------------------------------------------------------------


def _memory_path(args: argparse.Namespace, config: TeachbotConfig) -> Path:
    from memory.store import default_memory_path

    if args.memory:
        return Path(args.memory).expanduser()
    if config.memory.path:
        return Path(config.memory.path).expanduser()
    return default_memory_path()


def _open_store(path: Path, config: TeachbotConfig, write: bool) -> Any:
    """The memory at ``path``; a new file takes its learner and descriptor from the config."""
    from agent.core import open_memory

    return open_memory(path, config, write, check_descriptor=False)


def _describe_views(
    descriptor_name: str,
    config: TeachbotConfig,
    images: Sequence[str],
    box: tuple[int, int, int, int] | None,
    mask: str | None,
) -> np.ndarray:
    from perception.descriptors import DescriptorCache, make_descriptor
    from perception.vision.images import crop_view, load_image, load_mask

    descriptor = make_descriptor(descriptor_name)
    patches, masks = [], []
    for path in images:
        image = load_image(path)
        view_mask = load_mask(mask, image.shape[:2]) if mask else None
        if box is not None or view_mask is not None:
            image, view_mask = crop_view(image, box, view_mask)
        patches.append(image)
        masks.append(view_mask)
    descriptor.setup()
    if not config.descriptor.cache:
        return descriptor.describe_batch(patches, masks)
    with DescriptorCache(default_cache_dir() / "descriptors.sqlite") as cache:
        return cache.describe_batch(descriptor, patches, masks)


def _parse_box(text: str | None) -> tuple[int, int, int, int] | None:
    if text is None:
        return None
    try:
        x, y, w, h = (int(v) for v in text.split(","))
    except ValueError:
        raise UsageError(f"--box must be x,y,w,h in pixels, got {text!r}") from None
    return x, y, w, h


def _summarise_state(state: dict[str, np.ndarray]) -> dict[str, Any]:
    summary: dict[str, Any] = {}
    for key, value in state.items():
        if value.ndim == 0:
            summary[key] = value.item()
        elif value.ndim == 1 and value.size <= 64 and value.dtype.kind in "iu":
            summary[key] = value.tolist()
        else:
            summary[key] = {"shape": list(value.shape)}
    return summary


def _cmd_memory(args: argparse.Namespace, config: TeachbotConfig) -> int:
    """Everything that can be checked is checked read-only first: a bad command never
    creates or changes the memory file."""
    from memory.base import LabelError, check_label, read_portable

    action = args.action
    path = _memory_path(args, config)
    with _open_store(path, config, write=False) as current:
        known = set(current.labels())
        descriptor_name = current.descriptor or config.descriptor.name
        if action in ("forget", "relabel"):
            wanted = args.labels if action == "forget" else [args.old]
            for name in [check_label(name) for name in wanted]:
                if name not in known:
                    listing = ", ".join(sorted(known)[:10]) or "nothing yet"
                    raise LabelError(f"unknown label {name!r} (known: {listing})")
            if action == "relabel":
                check_label(args.new)
        label: str | None = None
        vectors: np.ndarray | None = None
        if action in ("learn", "recognize"):
            label = check_label(args.label) if action == "learn" else None
            vectors = _describe_views(
                descriptor_name, config, args.images, _parse_box(args.box), args.mask
            )
        if action == "import":
            read_portable(args.file)
        if action == "export" and Path(args.file).resolve() == path.resolve():
            raise UsageError(f"{args.file}: that is the memory itself; export to another file")
        if action in ("list", "show", "export", "recognize"):
            _memory_read(args, current, vectors)
            return 0
    with _open_store(path, config, write=True) as store:
        if action == "forget":
            for label in args.labels:
                _print_json({"forgot": label, "seq": store.forget(label)})
        elif action == "relabel":
            seq = store.relabel(args.old, args.new)
            _print_json({"relabelled": args.old, "as": args.new, "seq": seq})
        elif action == "import":
            labels = store.import_(args.file, replace=args.replace)
            _print_json({"imported": str(args.file), "labels": labels, "replace": args.replace})
        elif action == "learn" and label is not None and vectors is not None:
            for image, vector in zip(args.images, vectors, strict=True):
                seq = store.learn_one(vector, label)
                _print_json(
                    {
                        "image": image,
                        "label": label,
                        "seq": seq,
                        "vectors": store.stats().per_label[label],
                    }
                )
    return 0


def _memory_read(args: argparse.Namespace, store: Any, vectors: np.ndarray | None) -> None:
    from memory.base import LabelError, check_label

    action = args.action
    if action == "list":
        for label, size in store.stats().per_label.items():
            _print_json({"label": label, "vectors": size})
    elif action == "show" and args.label is None:
        stats = store.stats()
        _print_json(
            {
                "path": str(store.path),
                "learner": store.learner_name,
                "params": store.learner.params(),
                "descriptor": store.descriptor,
                "dim": store.dim,
                "labels": stats.n_labels,
                "stored_vectors": stats.stored_vectors,
                "updates": stats.n_updates,
                "integrity": store.integrity_check(),
            }
        )
    elif action == "show":
        label = check_label(args.label)
        if label not in store.labels():
            raise LabelError(f"unknown label {label!r}")
        _print_json(
            {
                "label": label,
                "vectors": store.stats().per_label[label],
                "state": _summarise_state(store.learner.label_state(label)),
                "events": [
                    {"seq": e.seq, "time": e.time, "op": e.op, **e.detail}
                    for e in store.events(label=label, limit=20)
                ],
            }
        )
    elif action == "export":
        store.export(args.file)
        _print_json({"exported": str(args.file), "labels": len(store.labels())})
    elif action == "recognize" and vectors is not None:
        for image, vector in zip(args.images, vectors, strict=True):
            rec = store.recognize(vector)
            _print_json(
                {
                    "image": image,
                    "label": None if rec.unknown else rec.label,
                    "best": rec.label,
                    "confidence": round(rec.confidence, 4),
                    "distance": None if not np.isfinite(rec.distance) else round(rec.distance, 6),
                    "unknown": rec.unknown,
                    "threshold": rec.threshold,
                }
            )


# -- dialogue -------------------------------------------------------------------------------


def _cmd_parse(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from dialogue.understanding import UtteranceParser

    d = config.dialogue
    parser = UtteranceParser(d.language, d.grammar)
    parser.setup()
    texts = args.texts if args.texts != ["-"] else [line.rstrip("\n") for line in sys.stdin]
    for text in texts:
        _print_json(parser.parse(text).as_dict())
    return 0


def _cmd_scenario(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from agent.harness.scenario import load_scenario, run_scenario

    files: list[Path] = []
    for name in args.files:
        path = Path(name)
        files.extend(sorted(path.glob("*.yaml")) if path.is_dir() else [path])
    if not files:
        raise UsageError(f"no scenario files in {', '.join(args.files)}")
    scenarios = [load_scenario(f) for f in files]  # every file is checked before any runs
    base = config if args.config else None
    results = []
    for scenario in scenarios:
        result = run_scenario(scenario, config=base, log_dir=args.log_dir)
        results.append(result)
        if result.status == "skipped":
            print(f"SKIP {scenario.name} ({scenario.path}): {result.reason}")
        elif result.status == "passed":
            print(f"PASS {scenario.name} ({scenario.path})")
        else:
            print(f"FAIL {scenario.name} ({scenario.path})")
            for failure in result.failures:
                print(f"     {failure}")
    passed = sum(r.status == "passed" for r in results)
    failed = sum(r.status == "failed" for r in results)
    skipped = sum(r.status == "skipped" for r in results)
    print(f"{passed} passed, {failed} failed" + (f", {skipped} skipped" if skipped else ""))
    if args.json:
        report = {
            "passed": passed,
            "failed": failed,
            "skipped": skipped,
            "scenarios": [r.as_dict() for r in results],
        }
        Path(args.json).write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return 0 if failed == 0 else 1


def _cmd_diagram(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from dialogue.conversation import mermaid_diagram

    text = mermaid_diagram()
    if args.out:
        Path(args.out).write_text(f"```mermaid\n{text}\n```\n", encoding="utf-8")
    else:
        print(text)
    return 0


# -- perception -----------------------------------------------------------------------------


def _cmd_perceive(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from perception.vision.frames import is_video, read_frames
    from perception.vision.perceiver import Perceiver, draw_overlay

    source = args.source
    video = is_video(source)
    frames = read_frames(source, every=args.every, max_frames=args.max_frames)
    last = None
    pc = config.perception
    size = args.process_size or pc.process_size
    if size < 64:
        raise UsageError(f"--process-size must be at least 64, got {size}")
    with Perceiver(
        video=video,
        process_size=size,
        smooth_window=pc.smooth_window,
        max_reach=pc.max_reach,
        targets=not args.no_target,
    ) as p:
        for frame in frames:
            result = p.process(frame.image, frame.time, frame.index)
            _print_json(result.as_dict())
            if args.overlay and (last is None or not video or result.target is not None):
                last = (frame.image, result)
    if args.overlay and last is not None:
        import cv2

        image = draw_overlay(*last)
        if not cv2.imwrite(args.overlay, cv2.cvtColor(image, cv2.COLOR_RGB2BGR)):
            raise UsageError(f"{args.overlay}: cannot write the overlay image")
    return 0


# -- speech ---------------------------------------------------------------------------------


def _cmd_transcribe(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from perception.speech import make_recognizer, transcribe

    engine = args.engine or config.speech.asr
    model = args.model or config.speech.asr_model
    grammar: str | list[str] | None = None
    if args.grammar:
        try:
            text = Path(args.grammar).read_text(encoding="utf-8")
        except OSError as exc:
            raise UsageError(f"{args.grammar}: cannot read the grammar ({exc})") from None
        grammar = (
            [ln.strip() for ln in text.splitlines() if ln.strip()] if engine == "vosk" else text
        )
    recognizer = make_recognizer(engine, model, grammar)
    recognizer.setup()
    try:
        for path in args.files:
            result, rtf = transcribe(path, recognizer)
            _print_json(
                {
                    "file": path,
                    "text": result.text,
                    "words": [
                        {
                            "word": w.word,
                            "start": round(w.start, 3),
                            "end": round(w.end, 3),
                            "conf": round(w.conf, 3),
                        }
                        for w in result.words
                    ],
                    "engine": result.engine,
                    "rtf": round(rtf, 4),
                }
            )
    finally:
        recognizer.close()
    return 0


# -- sessions -------------------------------------------------------------------------------


def _turn_printer(args: argparse.Namespace) -> Any:
    def show(turn: Any) -> None:
        if args.json:
            _print_json(
                {
                    "time": round(turn.time, 3),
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
    memory_path: Path,
    sources: dict[str, str | None],
    live: bool,
) -> Any:
    """One session through a fresh agent; the recorder (``--record``) and the speaker are
    closed whatever happens."""
    from agent.core import Agent
    from agent.session import Session, SessionRecorder
    from agent.voice import make_speaker

    recorder = SessionRecorder(args.record) if args.record else None
    if recorder is not None:
        recorder.snapshot_memory(memory_path)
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

    from agent.session import ScriptedSource, open_recording, video_frames, wav_chunks
    from perception.speech import read_audio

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
                from perception.vision.frames import read_frames

                next(iter(read_frames(args.video, max_frames=1)))  # likewise
                frames = ScriptedSource(video_frames(args.video), name=args.video)
            sources = {"audio": args.audio, "video": args.video}
        args.fps = _check_fps(args.fps if args.fps is not None else 5.0)
        summary = _run_session(args, config, audio, frames, memory, sources, live=False)
    return 130 if summary.interrupted else 0


def _cmd_live(args: argparse.Namespace, config: TeachbotConfig) -> int:
    """Camera and microphone; both are checked before anything starts, and a missing one is
    one error line that names what to configure. Ctrl-C is the normal end (exit 0)."""
    import time

    from agent.session import (
        CameraSource,
        MicrophoneSource,
        SessionError,
        check_microphone,
        open_camera,
    )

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
        except SessionError as exc:
            problems.append(str(exc))
    try:
        check_microphone(microphone)
    except SessionError as exc:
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
    memory = _memory_path(args, config)
    sources: dict[str, str | None] = {
        "microphone": str(microphone) if microphone is not None else "default",
        "camera": None if frames is None else str(camera),
    }
    _run_session(args, config, audio, frames, memory, sources, live=True)
    return 0


def _cmd_demo(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from agent.harness.demo import DEFAULT_VOICE, dataset_objects, run_demo

    objects = dataset_objects(args.dataset) if args.dataset else None

    def show(turn: Any) -> None:
        if args.json:
            _print_json(turn.as_dict())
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
        _print_json({"summary": report.as_dict()})
    else:
        print("summary (" + report.voice + "; objects: " + "; ".join(report.objects) + ")")
        for line in report.summary_lines():
            print(f"  {line}")
    return 0


# -- the parser -----------------------------------------------------------------------------


def build_parser() -> argparse.ArgumentParser:
    from agent.evaluate import PATCHES
    from memory.distances import DISTANCES
    from memory.learners import LEARNERS

    parser = _Parser(prog="teachbot", description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--config", help="YAML configuration file")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    ev = sub.add_parser("eval", help="the paper's protocol on a manifest dataset")
    ev.add_argument("--dataset", required=True, help="folder with manifest.csv")
    ev.add_argument("--descriptor", default="hcrgb", choices=("hcrgb", "hsv", "cnn", "fused"))
    ev.add_argument("--methods", help=f"comma-separated, from: {','.join(LEARNERS)} (default all)")
    ev.add_argument("--patches", default="manual", choices=PATCHES)
    ev.add_argument("--cap", type=_parse_cap, default=20, help="clusters per class, or none")
    ev.add_argument("--n", type=int, default=3, help="merges before each replacement")
    ev.add_argument("--k", type=int, default=3, help="voting neighbours")
    ev.add_argument("--distance", default="auto", choices=("auto", *DISTANCES))
    ev.add_argument("--seed", type=int, default=0)
    ev.add_argument("--fractions", type=_parse_fractions, help="e.g. 0.5,1.0 (default every 0.1)")
    ev.add_argument("--jobs", type=int, default=1, help="folds in parallel processes")
    ev.add_argument("--json", help="write the report here (- for stdout)")
    ev.add_argument("--plot", help="write a PNG of accuracy against stream fraction")
    ev.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    ev.add_argument("--no-cache", action="store_true", help="do not use the descriptor cache")
    ev.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    ev.set_defaults(handler=_cmd_eval)

    pa = sub.add_parser("parse", help="what an utterance means: one JSON line per text")
    pa.add_argument("texts", nargs="+", help="utterances (- reads one per line from stdin)")
    pa.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    pa.set_defaults(handler=_cmd_parse)

    sc = sub.add_parser("scenario", help="run scripted scenario files (or folders of them)")
    sc.add_argument("files", nargs="+")
    sc.add_argument("--json", help="write the per-turn report here")
    sc.add_argument("--log-dir", help="write each scenario's session log (JSON lines) here")
    sc.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    sc.set_defaults(handler=_cmd_scenario)

    dg = sub.add_parser("diagram", help="the dialogue state machine as a Mermaid diagram")
    dg.add_argument("--out", help="write a Markdown file with the diagram")
    dg.set_defaults(handler=_cmd_diagram)

    pe = sub.add_parser("perceive", help="interaction type and target per frame (JSON lines)")
    pe.add_argument("source", help="an image, a video file, or camera:N")
    pe.add_argument("--overlay", help="write a PNG with skeleton, hands, ray and target drawn")
    pe.add_argument("--every", type=int, default=1, help="process every N-th video frame")
    pe.add_argument("--max-frames", type=int, help="stop after this many processed frames")
    pe.add_argument("--process-size", type=int, help="longer side for the models (config: 480)")
    pe.add_argument("--no-target", action="store_true", help="interaction type only")
    pe.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    pe.set_defaults(handler=_cmd_perceive)

    tr = sub.add_parser("transcribe", help="speech to text: one JSON line per WAV file")
    tr.add_argument("files", nargs="+")
    tr.add_argument("--engine", choices=("pocketsphinx", "vosk", "text"), help="default: config")
    tr.add_argument("--model", help="model folder (config speech.asr_model)")
    tr.add_argument("--grammar", help="a JSGF file (pocketsphinx) or one phrase per line (vosk)")
    tr.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    tr.set_defaults(handler=_cmd_transcribe)

    mem = sub.add_parser("memory", help="the persistent object memory")
    mem.add_argument("--memory", help="the memory file (default from the config)")
    mem.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    mem_sub = mem.add_subparsers(dest="action", required=True, parser_class=_Parser)
    mem_sub.add_parser("list", help="one JSON line per known object")
    show = mem_sub.add_parser("show", help="the memory, or one object in detail")
    show.add_argument("label", nargs="?")
    forget = mem_sub.add_parser("forget", help="forget objects")
    forget.add_argument("labels", nargs="+")
    relabel = mem_sub.add_parser("relabel", help="rename an object (joins a known one)")
    relabel.add_argument("old")
    relabel.add_argument("new")
    export = mem_sub.add_parser("export", help="write a portable file")
    export.add_argument("file")
    imp = mem_sub.add_parser("import", help="add the objects of a portable file")
    imp.add_argument("file")
    imp.add_argument("--replace", action="store_true", help="empty this memory first")
    for name, text in (
        ("learn", "learn views of one object"),
        ("recognize", "what is this? for each image"),
    ):
        p = mem_sub.add_parser(name, help=text)
        p.add_argument("images", nargs="+")
        if name == "learn":
            p.add_argument("--label", required=True)
        p.add_argument("--box", help="crop x,y,w,h before describing")
        p.add_argument("--mask", help="object mask image")
    mem.set_defaults(handler=_cmd_memory)
    for name, text in (
        ("replay", "a recorded session folder, or WAV and video files, through the agent"),
        ("live", "camera and microphone: the robot's teaching session (Ctrl-C ends it)"),
    ):
        p = sub.add_parser(name, help=text)
        if name == "replay":
            p.add_argument("folder", nargs="?", help="a folder written by --record")
            p.add_argument("--audio", help="a WAV file (any rate and channels)")
            p.add_argument("--video", help="a video file")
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
        p.add_argument("--tts", choices=("espeak", "none"), help="spoken replies (speech.tts)")
        p.add_argument("--json", action="store_true", help="one JSON line per turn")
        p.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
        p.set_defaults(handler=_cmd_replay if name == "replay" else _cmd_live)

    de = sub.add_parser("demo", help="a whole teaching session from synthesised speech and photos")
    de.add_argument("--voice", default=None, help="the person's TTS: flite:rms (default), ...")
    de.add_argument("--dataset", help="a manifest dataset folder instead of the bundled photos")
    de.add_argument("--memory", help="the memory file (default: a temporary one)")
    de.add_argument("--tts", choices=("espeak", "none"), help="spoken replies (speech.tts)")
    de.add_argument("--out", help="write the synthesised inputs, reply WAVs and the log here")
    de.add_argument("--json", action="store_true", help="JSON lines instead of the printout")
    de.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    de.set_defaults(handler=_cmd_demo)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    from agent.harness.scenario import ScenarioError
    from memory.base import MemoryInputError
    from memory.evaluation.dataset import DatasetError

    try:
        args = build_parser().parse_args(argv)
        config = load_config(args.config)
        return int(args.handler(args, config))
    except KeyboardInterrupt:
        sys.stderr.write("teachbot: interrupted\n")
        return 130
    except (UsageError, ConfigError, MemoryInputError, DatasetError, ScenarioError) as exc:
        return _fail(str(exc))
    except (ValueError, OSError, RuntimeError, sqlite3.Error) as exc:
        return _fail(f"{type(exc).__name__}: {exc}" if not str(exc) else str(exc))


def _fail(message: str) -> int:
    line = " ".join(message.split()) or "error"
    sys.stderr.write(f"teachbot: error: {line}\n")
    return 2
