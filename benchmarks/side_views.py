"""Where a silent "other side" falls against the open-set threshold (the extra-view rule).

    python benchmarks/side_views.py [--data ../shared/data] [--objects 25] [--descriptor hcrgb]

After a one-view teach the robot asks for another side and takes silent views: within the
open-set threshold of the object as its side, between 1 and ``guess_within`` (1.5) times it
with a question ("Is this the mug from another side?"), further not at all. For every
``--objects``-th COIL-100 object taught from its 0-degree view (alone, or with two other
objects known), this counts its own 20/40/90/180-degree views and five other objects' views
by band: what the rule learns silently, asks about, or refuses.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from teachbot.memory.distances import auto_distance
from teachbot.memory.learners import make_learner
from teachbot.perception.descriptors import make_descriptor

ANGLES = (20, 40, 90, 180)
BANDS = ("within 1x", "1x-1.5x", "beyond or another's")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    shared = Path(__file__).resolve().parents[2] / "shared/data"
    ap.add_argument("--data", type=Path, default=shared)
    ap.add_argument("--objects", type=int, default=25)
    ap.add_argument("--descriptor", default="hcrgb")
    args = ap.parse_args()
    coil = args.data / "coil100"
    if not coil.is_dir():
        raise SystemExit(f"no COIL-100 at {coil} (see ../shared/data/README.md)")
    every = max(1, 100 // args.objects)
    objs = sorted(p for p in coil.iterdir() if p.is_dir())[::every][: args.objects]
    describer = make_descriptor(args.descriptor)

    def vec(path: Path) -> np.ndarray:
        return describer.describe(cv2.cvtColor(cv2.imread(str(path)), cv2.COLOR_BGR2RGB))

    views = {o.name: {a: vec(o / f"{a:03d}.png") for a in (0, *ANGLES)} for o in objs}
    distance = auto_distance(args.descriptor)
    print(f"{len(objs)} COIL-100 objects, {args.descriptor}, {distance}")
    print("| objects known | views of | " + " | ".join(BANDS) + " |")
    print("|---|---|" + "---|" * len(BANDS))
    for known in (1, 3):
        counts = {"its own other sides": [0, 0, 0], "other objects": [0, 0, 0]}
        for i, obj in enumerate(objs):
            memory = make_learner("incremental", distance=distance)
            names = [obj.name] + [objs[(i + j + 1) % len(objs)].name for j in range(known - 1)]
            for name in names:
                memory.learn_one(views[name][0], name)

            for a in ANGLES:
                counts["its own other sides"][_band(memory, views[obj.name][a], obj.name)] += 1
            for j in range(5):
                other = objs[(i + known + j + 3) % len(objs)].name
                counts["other objects"][_band(memory, views[other][20], obj.name)] += 1
        for what, row in counts.items():
            print(f"| {known} | {what} | " + " | ".join(str(n) for n in row) + " |")


def _band(memory: Any, x: np.ndarray, want: str) -> int:
    """0: within the threshold of ``want``; 1: within 1.5x; 2: further, or nearer another."""
    rec = memory.recognize(x)
    nearest, d = min(rec.neighbours, key=lambda n: n[1])
    if nearest != want or rec.threshold is None:
        return 2
    return 0 if d <= rec.threshold else (1 if d <= 1.5 * rec.threshold else 2)


if __name__ == "__main__":
    main()
