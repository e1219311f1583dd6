"""Held-object segmentations compared on the painted GestureIMT clips; prints a markdown table.

    python benchmarks/perception_held.py [--every 3] [--half dev|heldout|all]

On every frame where the hand model finds a hand and the painted object is in view (the
split and the paint reference of ``benchmarks/perception_show.py``: dev 01-06, held-out
07-12), each method is prompted with the same hands and scored by the IoU of its box with the
paint's box:

- ``grabcut``, ``watershed``: ``teachbot.perception.vision.held`` (landmark seeds, the cut by
  OpenCV's GrabCut or watershed, the rejections);
- ``box grabcut`` (the code before issue 25): ``refine_region`` (GrabCut on a box around the
  hands grown 1.5 hand sizes, hands and nearby skin excluded);
- ``selfie``: MediaPipe's selfie segmentation (``selfie_segmentation_landscape.tflite``, in the
  installed wheel) minus skin, the part of its person mask touching the hand: it takes a held
  object for part of the person on some frames and for background on others.

The body model sees the frames with auto gain (``MediaPipeBody(enhance="gain")``), and the
share of painted frames with a hand is printed for ``gain``, ``clahe`` and ``none`` too.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from perception_show import CLIPS, DEV, HELDOUT, box_iou, paint_box  # noqa: E402

from teachbot.perception.vision.body import BodyObservation, HandObservation  # noqa: E402


def _box_grabcut(
    frame: np.ndarray, body: BodyObservation, hands: tuple[HandObservation, ...]
) -> Any:
    from teachbot.perception.vision.candidates import refine_region
    from teachbot.perception.vision.targets import _hand_hull, skin_mask

    height, width = frame.shape[:2]
    boxes = np.array([[*h.box] for h in hands], dtype=np.float64)
    size = max(h.size for h in hands)
    grow = 0.6 * size if len(hands) > 1 else 1.5 * size
    x0 = max(0.0, boxes[:, 0].min() - grow)
    y0 = max(0.0, boxes[:, 1].min() - grow)
    x1 = min(float(width), (boxes[:, 0] + boxes[:, 2]).max() + grow)
    y1 = min(float(height), (boxes[:, 1] + boxes[:, 3]).max() + grow)
    seed = (int(x0), int(y0), max(2, int(x1 - x0)), max(2, int(y1 - y0)))
    exclude = np.zeros((height, width), bool)
    skin = skin_mask(frame)
    for hand in hands:
        exclude |= _hand_hull((height, width), hand, 0.15) | (
            skin & _hand_hull((height, width), hand, 0.6)
        )
    found = refine_region(frame, seed, exclude=exclude)
    return None if found is None else found.box


class _Selfie:
    def __init__(self) -> None:
        import mediapipe as mp

        self.model = mp.solutions.selfie_segmentation.SelfieSegmentation(model_selection=1)

    def __call__(
        self, frame: np.ndarray, body: BodyObservation, hands: tuple[HandObservation, ...]
    ) -> Any:
        import cv2

        from teachbot.perception.vision.targets import _hand_hull, skin_mask

        person = self.model.process(frame).segmentation_mask > 0.5
        shape = frame.shape[:2]
        hand = np.zeros(shape, bool)
        near = np.zeros(shape, bool)
        for h in hands:
            hand |= _hand_hull(shape, h, 0.1)
            near |= _hand_hull(shape, h, 3.0)
        region = person & near & ~hand & ~skin_mask(frame)
        _, labels = cv2.connectedComponents(region.astype(np.uint8))
        touch = np.unique(labels[_hand_hull(shape, hands[0], 0.4) & region])
        touch = touch[touch > 0]
        if not len(touch):
            return None
        ys, xs = np.nonzero(np.isin(labels, touch))
        return int(xs.min()), int(ys.min()), int(np.ptp(xs) + 1), int(np.ptp(ys) + 1)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--every", type=int, default=3, help="every N-th video frame (tracking)")
    ap.add_argument("--half", choices=("dev", "heldout", "all"), default="all")
    args = ap.parse_args(argv)
    if args.every < 1:
        print("--every must be at least 1", file=sys.stderr)
        return 2
    if not (CLIPS / "01.mp4").is_file():
        print(f"no benchmark data: {CLIPS} (../shared/data) is absent", file=sys.stderr)
        return 2
    from teachbot.perception.vision.body import MediaPipeBody
    from teachbot.perception.vision.frames import read_frames
    from teachbot.perception.vision.held import held_object
    from teachbot.perception.vision.interaction import hand_groups

    def ours(method: str) -> Callable[..., Any]:
        def run(
            frame: np.ndarray, body: BodyObservation, hands: tuple[HandObservation, ...]
        ) -> Any:
            found = held_object(frame, body, hands, method)
            return None if found is None else found.box

        return run

    methods: dict[str, Callable[..., Any]] = {
        "grabcut": ours("grabcut"),
        "watershed": ours("watershed"),
        "box grabcut (before)": _box_grabcut,
        "selfie": _Selfie(),
    }
    print(f"every {args.every}th frame, tracking mode\n")
    print(
        "| half | enhance | painted frames | with a hand | method "
        "| IoU>=0.5 (of frames with a hand) | median ms |"
    )
    print("|---|---|---|---|---|---|---|")
    halves = [("dev 01-06", DEV), ("held-out 07-12", HELDOUT)]
    halves = [h for h in halves if args.half in ("all", "dev" if h[1] is DEV else "heldout")]
    for half, clips in halves:
        for enhance in ("gain", "clahe", "none"):
            painted = with_hand = 0
            hits: dict[str, int] = dict.fromkeys(methods, 0)
            ms: dict[str, list[float]] = {m: [] for m in methods}
            for name in clips:
                body_model = MediaPipeBody(video=True, enhance=enhance)
                body_model.setup()
                try:
                    for f in read_frames(CLIPS / f"{name}.mp4", every=args.every):
                        body = body_model.observe(f.image, f.time)
                        gt = paint_box(f.image)
                        if gt is None:
                            continue
                        painted += 1
                        if not body.hands:
                            continue
                        with_hand += 1
                        if enhance != "gain":
                            continue  # the methods are compared on the default input only
                        for m, fn in methods.items():
                            t0 = time.perf_counter()
                            box = None
                            for group in hand_groups(body.hands):
                                box = fn(f.image, body, group)
                                if box is not None:
                                    break
                            ms[m].append((time.perf_counter() - t0) * 1e3)
                            hits[m] += box_iou(box, gt) >= 0.5
                finally:
                    body_model.close()
            share = f"{with_hand / max(1, painted):.2f}"
            if enhance != "gain":
                print(f"| {half} | {enhance} | {painted} | {share} | - | - | - |")
                continue
            for m in methods:
                print(
                    f"| {half} | {enhance} | {painted} | {share} | {m} | "
                    f"{hits[m] / max(1, with_hand):.2f} | {statistics.median(ms[m]):.1f} |"
                )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
