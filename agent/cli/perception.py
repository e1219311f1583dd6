"""``teachbot perceive``: interaction type and target per camera frame."""

from __future__ import annotations

import argparse
from typing import Any

from agent.cli.common import UsageError, print_json
from agent.config import TeachbotConfig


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
            print_json(result.as_dict())
            if args.overlay and (last is None or not video or result.target is not None):
                last = (frame.image, result)
    if args.overlay and last is not None:
        import cv2

        image = draw_overlay(*last)
        if not cv2.imwrite(args.overlay, cv2.cvtColor(image, cv2.COLOR_RGB2BGR)):
            raise UsageError(f"{args.overlay}: cannot write the overlay image")
    return 0


def register(sub: Any) -> None:
    """Add this family's sub-commands."""
    pe = sub.add_parser("perceive", help="interaction type and target per frame (JSON lines)")
    pe.add_argument("source", help="an image, a video file, or camera:N")
    pe.add_argument("--overlay", help="write a PNG with skeleton, hands, ray and target drawn")
    pe.add_argument("--every", type=int, default=1, help="process every N-th video frame")
    pe.add_argument("--max-frames", type=int, help="stop after this many processed frames")
    pe.add_argument("--process-size", type=int, help="longer side for the models (config: 480)")
    pe.add_argument("--no-target", action="store_true", help="interaction type only")
    pe.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    pe.set_defaults(handler=_cmd_perceive)
