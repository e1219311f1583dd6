"""``teachbot perceive``: interaction type and target per camera frame."""

from __future__ import annotations

import argparse
import contextlib
import time
from pathlib import Path
from typing import Any

from teachbot.agent.cli.common import UsageError, print_json
from teachbot.agent.config import TeachbotConfig


def _cmd_perceive(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from teachbot.perception.events import InteractionKind
    from teachbot.perception.vision.frames import is_video, read_frames
    from teachbot.perception.vision.perceiver import Perceiver, draw_overlay

    pc = config.perception
    size = args.process_size or pc.process_size
    if size < 64:
        raise UsageError(f"--process-size must be at least 64, got {size}")
    if args.overlay and len(args.sources) > 1:
        raise UsageError("--overlay draws one source: give one image or video with it")
    for source in args.sources:
        if not source.startswith("camera:") and not Path(source).is_file():
            what = "a folder, not an image or video" if Path(source).is_dir() else "no such file"
            raise UsageError(f"{source}: {what}")

    def perceiver(video: bool) -> Perceiver:
        options = {**pc.perceiver_options(), "process_size": size}
        return Perceiver(video=video, targets=not args.no_target, **options)

    last = None

    def run(p: Perceiver, source: str, video: bool) -> None:
        nonlocal last
        for frame in read_frames(source, every=args.every, max_frames=args.max_frames):
            result = p.process(frame.image, frame.time, frame.index)
            record = {"source": source, **result.as_dict()}
            speak: list[Any] = []
            if not args.no_target and result.interaction is InteractionKind.NONE:
                # no gesture: the objects in view that speak-only teaching chooses from
                t0 = time.perf_counter()
                speak = p.candidates(frame.image, result.body)
                record["candidates_ms"] = round((time.perf_counter() - t0) * 1e3, 1)
                record["candidates"] = [
                    {"box": [int(v) for v in t.box], "score": round(float(t.score), 3)}
                    for t in speak
                ]
            print_json(record)
            if args.overlay and (last is None or not video or result.target is not None):
                last = (frame.image, result, speak)

    with contextlib.ExitStack() as stack:
        stills: Perceiver | None = None  # one for all the images: no tracking between them
        for source in args.sources:
            if is_video(source):
                with perceiver(True) as p:  # a video's tracking starts afresh
                    run(p, source, True)
                continue
            if stills is None:
                stills = stack.enter_context(perceiver(False))
            run(stills, source, False)
    if args.overlay and last is not None:
        import cv2

        image = draw_overlay(last[0], last[1])
        _draw_candidates(image, last[2])
        if not cv2.imwrite(args.overlay, cv2.cvtColor(image, cv2.COLOR_RGB2BGR)):
            raise UsageError(f"{args.overlay}: cannot write the overlay image")
    return 0


def _draw_candidates(image: Any, targets: list[Any]) -> None:
    """Speak-only candidates: numbered orange boxes (what "this is X" without a gesture sees)."""
    import cv2

    scale = max(1, round(max(image.shape[:2]) / 500))
    for number, target in enumerate(targets, 1):
        x, y, w, h = (int(v) for v in target.box)
        cv2.rectangle(image, (x, y), (x + w, y + h), (255, 140, 0), scale)
        cv2.putText(image, str(number), (x + 2, y + 12 * scale), cv2.FONT_HERSHEY_SIMPLEX,
                    0.4 * scale, (255, 140, 0), scale)  # fmt: skip


def register(sub: Any) -> None:
    """Add this family's sub-commands."""
    pe = sub.add_parser("perceive", help="interaction type and target per frame (JSON lines)")
    pe.add_argument(
        "sources", nargs="+", help="images, video files or camera:N (each line names its source)"
    )
    pe.add_argument(
        "--overlay",
        help="write a PNG with skeleton, hands, ray, target and the speak-only candidates",
    )
    pe.add_argument("--every", type=int, default=1, help="process every N-th video frame")
    pe.add_argument("--max-frames", type=int, help="stop after this many processed frames")
    pe.add_argument("--process-size", type=int, help="longer side for the models (config: 480)")
    pe.add_argument("--no-target", action="store_true", help="interaction type only")
    pe.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    pe.set_defaults(handler=_cmd_perceive)
