"""Show on footage of people holding objects up: a held-out scorer; prints a markdown table.

    python benchmarks/perception_show.py [--every 2] [--baseline REV] [--half dev|heldout|all]

The split, chosen before any change to perception (issue 25) and never tuned across:

- dev (develop on): GestureIMT clips 01-06;
- held-out (measure only): clips 07-12, plus the raw ``show_tissue_box.mp4`` and the NICO
  non-pointing clip and pointing frames (kept-behaviour checks, never tuned on either).

Ground truth on clips 01-12: the object is painted red over a dimmed frame; the paint (red
well above green and blue) is the object's mask, its box the reference. A frame counts when the
paint covers at least 0.3% of it (the object in view); "usable" = the perceiver called show
*and* its target box has IoU >= 0.5 with the paint's box. On ``show_tissue_box.mp4`` the
reference is a box drawn by hand on every 10th frame (``TISSUE_BOXES`` below, drawn by eye on
the frames, not by any detector); a show frame's target is "on the tissue box" at IoU >= 0.5.
The non-pointing clip: share of frames called point or show. NICO: interaction type right on
17 frames (15 point, 2 none) and, for the pointing ones, the target on the labelled block.

Time: on the first 90 frames of clip 01 and all of show_tissue_box (tracking mode), raw
MediaPipe pose + hands on the full 640x480 frame, one after the other, against the whole
``Perceiver.process`` (body, hands, rule, target), alternating frame by frame in one process;
medians and their ratio.

What was looked at while developing, honestly: clips 01-06 (tuned on), the NICO frames and the
non-pointing clip (checked after each change, never tuned on), CORe50 (raw hand-held frames,
for the failure cases of raw footage). The tissue-box clip was held out until the first runs
of the new rule called show on 6%, then 35% of its frames. Two changes followed those numbers:
the face as background reduced to the face's skin (reasoned: an object held before the face;
it raised the dev clips too), and, after its frames' rejection reasons were looked at once,
the span between two hands as sure object. Its number is therefore not a clean held-out one;
clips 07-12 are: nothing was tuned on them (three of their frames each were seen in a contact
sheet of every clip before any change, and their scores were printed by the runs in between).

Later, on the dev half only (issue 25's second session): the dev frames sorted by why each
was not usable (no hand found, outvoted after a no-hand gap, target smaller than the paint,
...), and the hold-over's length tried at 0.3, 1.0, 2.0 s and unbounded on clips 01-06 with
``--half dev`` (1.0 s kept); clips 07-12 were run only in the final old-and-new run.

``--baseline REV`` runs the same scorer on the tree of git revision REV (``git archive`` into
a temporary folder, imported from there in a subprocess) before the working tree, so old and
new are measured in one run. Every run of each tree is a subprocess of its own
(``--worker ROOT``) that prints its per-frame records as JSON.

First run, on the unchanged code (c42dcdf, ``--every 2``, 08:22 UTC, before any of issue 25's
changes; the tissue box rescored from that run's records once its boxes were drawn):

    | measure | dev 01-06 | held-out 07-12 |
    |---|---|---|
    | usable show box (show + IoU>=0.5) | 0.25 | 0.30 |
    | show called | 0.42 | 0.76 |
    | show frames without target | 0.27 | 0.47 |
    | usable per clip | 0.22 0.02 0.00 0.01 0.67 0.65 | 0.47 0.69 0.08 0.00 0.42 0.14 |
    | tissue box: show frames on the box | 0.47 (19 judged, show on all) | |
    | non-pointing clip called point or show | 0.196 (33/168) | |
    | NICO type / target | 17/17, 15/15 | |
    | time: raw pose + hands / Perceiver.process | 71.2 / 79.9 ms, ratio 1.12 | |
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parents[1]
DATA = HERE.parent / "shared" / "data"
CLIPS = DATA / "gestureimt" / "clips"
DEV = [f"{i:02d}" for i in range(1, 7)]
HELDOUT = [f"{i:02d}" for i in range(7, 13)]
#: Paint share of a frame from which the object counts as in view.
MIN_PAINT = 0.003

#: show_tissue_box.mp4: the tissue box drawn by hand (x, y, w, h) on every 10th frame, read
#: off the frames with a grid over them (the box only, without the fingers around it).
TISSUE_BOXES: dict[int, tuple[int, int, int, int]] = {
    0: (95, 300, 445, 170),
    10: (110, 140, 320, 212),
    20: (120, 115, 325, 235),
    30: (115, 105, 330, 240),
    40: (122, 70, 326, 235),
    50: (150, 40, 335, 230),
    60: (190, 45, 340, 220),
    70: (235, 75, 345, 215),
    80: (240, 120, 360, 215),
    90: (225, 170, 365, 220),
    100: (200, 200, 355, 200),
    110: (165, 205, 335, 220),
    120: (120, 190, 350, 225),
    130: (100, 160, 340, 235),
    140: (95, 125, 340, 235),
    150: (98, 110, 327, 235),
    160: (105, 105, 325, 220),
    170: (115, 105, 320, 220),
    180: (110, 105, 320, 220),
}

Box = tuple[int, int, int, int]


def box_iou(a: Box | None, b: Box | None) -> float:
    if a is None or b is None:
        return 0.0
    ax, ay, aw, ah = a
    bx, by, bw, bh = b
    w = max(0, min(ax + aw, bx + bw) - max(ax, bx))
    h = max(0, min(ay + ah, by + bh) - max(ay, by))
    inter = w * h
    return inter / max(1, aw * ah + bw * bh - inter)


def paint_box(rgb: np.ndarray) -> Box | None:
    """The painted object's box: red well above green and blue, specks opened away, the parts
    holding at least 15% of the largest part's paint (a cup and its handle, a brush's stick)."""
    import cv2

    img = rgb.astype(np.int16)
    red = ((img[..., 0] - np.maximum(img[..., 1], img[..., 2]) > 60) & (img[..., 0] > 100)).astype(
        np.uint8
    )
    red = cv2.morphologyEx(red, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    if red.mean() < MIN_PAINT:
        return None
    n, _, stats, _ = cv2.connectedComponentsWithStats(red)
    if n <= 1:
        return None
    areas = stats[1:, 4]
    keep = [i + 1 for i in range(n - 1) if areas[i] >= 0.15 * areas.max()]
    x0 = min(stats[i, 0] for i in keep)
    y0 = min(stats[i, 1] for i in keep)
    x1 = max(stats[i, 0] + stats[i, 2] for i in keep)
    y1 = max(stats[i, 1] + stats[i, 3] for i in keep)
    return int(x0), int(y0), int(x1 - x0), int(y1 - y0)


# ---------------------------------------------------------------- worker (one tree's code)


def _worker(root: Path, every: int, clips: list[str], timing: bool) -> dict[str, Any]:
    sys.path.insert(0, str(root))
    import cv2

    from teachbot.perception.vision.frames import read_frames
    from teachbot.perception.vision.perceiver import Perceiver

    out: dict[str, Any] = {"clips": {}, "nico": {}, "timing": {}}
    for name in clips:
        rows = []
        with Perceiver(video=True).setup() as p:
            for f in read_frames(CLIPS / f"{name}.mp4", every=every):
                r = p.process(f.image, f.time, f.index)
                box = list(r.target.box) if r.target is not None else None
                gt = paint_box(f.image) if name != "show_tissue_box" else None
                raw = getattr(r, "raw", None)  # this frame's own kind (trees after issue 25)
                kinds = [str(r.interaction), None if raw is None else str(raw)]
                rows.append([f.index, kinds[0], box, list(gt) if gt else None, f.time, kinds[1]])
        out["clips"][name] = rows
    rows = []
    with Perceiver(video=True).setup() as p:
        for f in read_frames(DATA / "pointing_nico" / "no_pointing_gestures.avi", every=1):
            rows.append(str(p.process(f.image, f.time, f.index).interaction))
    out["no_pointing"] = rows
    sys.path.insert(0, str(HERE))
    from tests.conftest import block_colour

    folder = DATA / "pointing_nico"
    types = targets = 0
    manifest = list(csv.DictReader((folder / "manifest.csv").open()))
    with Perceiver(video=False).setup() as p:
        for row in manifest:
            frame = cv2.cvtColor(cv2.imread(str(folder / row["path"])), cv2.COLOR_BGR2RGB)
            r = p.process(frame)
            types += str(r.interaction) == row["interaction"]
            if row["interaction"] == "point" and r.target is not None:
                targets += block_colour(*r.target.patch(frame)) == row["target"]
    out["nico"] = {"types": types, "targets": targets, "n": len(manifest)}
    if timing:
        out["timing"] = _timing(read_frames, Perceiver)
    return out


def _timing(read_frames: Any, perceiver_cls: Any) -> dict[str, float]:
    import mediapipe as mp

    sets = [
        [f.image for f in read_frames(CLIPS / "01.mp4", max_frames=90)],
        [f.image for f in read_frames(CLIPS / "show_tissue_box.mp4")],
    ]
    raw_ms: list[float] = []
    our_ms: list[float] = []
    for frames in sets:
        raw_hands = mp.solutions.hands.Hands(static_image_mode=False, max_num_hands=2)
        raw_pose = mp.solutions.pose.Pose(static_image_mode=False)
        with perceiver_cls(video=True).setup() as ours:
            for i, frame in enumerate(frames):
                for which in (0, 1) if i % 2 == 0 else (1, 0):
                    t0 = time.perf_counter()
                    if which == 0:
                        raw_hands.process(frame)
                        raw_pose.process(frame)
                        if i >= 5:
                            raw_ms.append((time.perf_counter() - t0) * 1e3)
                    else:
                        ours.process(frame, i / 30.0, i)
                        if i >= 5:
                            our_ms.append((time.perf_counter() - t0) * 1e3)
        raw_hands.close()
        raw_pose.close()
    raw, our = statistics.median(raw_ms), statistics.median(our_ms)
    return {"frames": len(raw_ms), "raw": raw, "ours": our, "ratio": our / raw}


# ---------------------------------------------------------------- scoring and the table


def _clip_scores(rows: list[list[Any]]) -> dict[str, float]:
    scored = [r for r in rows if r[3] is not None]
    n = len(scored)
    show = [r for r in scored if r[1] == "show"]
    usable = [r for r in show if box_iou(r[2], r[3]) >= 0.5]
    return {
        "frames": n,
        "unpainted": len(rows) - n,
        "show": len(show) / max(1, n),
        "usable": len(usable) / max(1, n),
        "no_target": sum(r[2] is None for r in show) / max(1, len(show)),
        "usable_n": len(usable),
    }


def _onset_delays(rows: list[list[Any]]) -> list[float]:
    """Seconds from the first frame of a raw point/show run to the frame that reports it."""
    delays: list[float] = []
    start: tuple[str, float] | None = None
    previous = "none"
    for r in rows:
        kind, t, raw = r[1], r[4], r[5]
        if raw is None:
            return []
        if start is None or raw != start[0]:
            start = (raw, t)
        if kind in ("point", "show") and kind != previous and start[0] == kind:
            delays.append(t - start[1])
        previous = kind
    return delays


def _tissue(rows: list[list[Any]]) -> dict[str, float]:
    judged = [r for r in rows if r[0] in TISSUE_BOXES]
    show = [r for r in judged if r[1] == "show"]
    on = [r for r in show if box_iou(r[2], TISSUE_BOXES[r[0]]) >= 0.5]
    return {
        "judged": len(judged),
        "show": len(show) / max(1, len(judged)),
        "on_box": len(on) / max(1, len(show)),
        "all_show": sum(r[1] == "show" for r in rows) / max(1, len(rows)),
    }


def _run_tree(root: Path, args: argparse.Namespace, clips: list[str]) -> dict[str, Any]:
    cmd = [sys.executable, str(Path(__file__).resolve()), "--worker", str(root)]
    cmd += ["--every", str(args.every), "--clips", ",".join(clips)]
    if args.no_timing:
        cmd.append("--no-timing")
    env = {**os.environ, "PYTHONPATH": str(root)}
    done = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False)
    if done.returncode != 0:
        raise SystemExit(f"the worker for {root} failed:\n{done.stderr[-3000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def _export(rev: str, into: Path) -> Path:
    archive = into / "tree.tar"
    with archive.open("wb") as fh:
        subprocess.run(["git", "-C", str(HERE), "archive", rev], stdout=fh, check=True)
    with tarfile.open(archive) as tar:
        tar.extractall(into / "tree", filter="tar")
    return into / "tree"


def _pooled(result: dict[str, Any], names: list[str]) -> dict[str, float]:
    rows = [r for n in names if n in result["clips"] for r in result["clips"][n]]
    return _clip_scores(rows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--every", type=int, default=2, help="every N-th video frame (tracking)")
    ap.add_argument("--baseline", help="a git revision to measure beside the working tree")
    ap.add_argument("--half", choices=("dev", "heldout", "all"), default="all")
    ap.add_argument("--no-timing", action="store_true", help="skip the time measurement")
    ap.add_argument("--json", help="write every tree's per-frame records here")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    ap.add_argument("--clips", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.every < 1:
        print("--every must be at least 1", file=sys.stderr)
        return 2
    if not (CLIPS / "01.mp4").is_file():
        print(f"no benchmark data: {CLIPS} (../shared/data) is absent", file=sys.stderr)
        return 2
    if args.worker:
        result = _worker(
            Path(args.worker), args.every, args.clips.split(","), timing=not args.no_timing
        )
        print(json.dumps(result))
        return 0
    clips = {"dev": DEV, "heldout": HELDOUT, "all": DEV + HELDOUT}[args.half]
    clips = [*clips, "show_tissue_box"]
    trees: list[tuple[str, dict[str, Any]]] = []
    with tempfile.TemporaryDirectory() as tmp:
        if args.baseline:
            trees.append((args.baseline, _run_tree(_export(args.baseline, Path(tmp)), args, clips)))
        trees.append(("working tree", _run_tree(HERE, args, clips)))
    if args.json:
        Path(args.json).write_text(json.dumps(dict(trees)))
    names = [n for n, _ in trees]
    print(f"every {args.every}th frame; split: dev 01-06, held-out 07-12 (+ the checks below)\n")
    print("| measure | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))

    def line(label: str, cells: list[str]) -> None:
        print(f"| {label} | " + " | ".join(cells) + " |")

    for half, members in (("dev 01-06", DEV), ("held-out 07-12", HELDOUT)):
        if not any(m in clips for m in members):
            continue
        s = [_pooled(r, members) for _, r in trees]
        line(f"{half}: usable show box (show + IoU>=0.5)", [f"**{x['usable']:.2f}**" for x in s])
        line(f"{half}: show called", [f"{x['show']:.2f}" for x in s])
        line(f"{half}: show frames without target", [f"{x['no_target']:.2f}" for x in s])
        line(f"{half}: frames scored (object painted)", [str(x["frames"]) for x in s])
        per = [
            " ".join(f"{_clip_scores(r['clips'][m])['usable']:.2f}" for m in members if m in clips)
            for _, r in trees
        ]
        line(f"{half}: usable per clip", per)
    delays = []
    for _, r in trees:
        d = [x for rows in r["clips"].values() for x in _onset_delays(rows)]
        delays.append(f"{statistics.median(d):.2f} s ({len(d)} onsets)" if d else "-")
    line("gesture onset: median delay from its first frame to its report", delays)
    t = [_tissue(r["clips"]["show_tissue_box"]) for _, r in trees]
    line(
        "tissue box: show frames with the target on the box (IoU>=0.5 vs drawn)",
        [f"{x['on_box']:.2f} (of {x['show']:.2f} show, {x['judged']} judged)" for x in t],
    )
    line("tissue box: show called, all frames", [f"{x['all_show']:.2f}" for x in t])
    fp = []
    for _, r in trees:
        kinds = r["no_pointing"]
        bad = sum(k in ("point", "show") for k in kinds)
        fp.append(f"{bad / len(kinds):.3f} ({bad}/{len(kinds)})")
    line("non-pointing clip: called point or show", fp)
    line(
        "NICO frames: type right / target on the block",
        [f"{r['nico']['types']}/{r['nico']['n']}, {r['nico']['targets']}/15" for _, r in trees],
    )
    if not args.no_timing:
        line("time: raw pose + hands, median ms", [f"{r['timing']['raw']:.1f}" for _, r in trees])
        line("time: Perceiver.process, median ms", [f"{r['timing']['ours']:.1f}" for _, r in trees])
        line("time: ratio (target <= 1.3)", [f"{r['timing']['ratio']:.2f}" for _, r in trees])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
