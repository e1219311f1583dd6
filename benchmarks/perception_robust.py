"""Show on input the show rule was not tuned on: every frame, stills, HuTics, other cameras.

    python benchmarks/perception_robust.py [--baseline REV] [--parts clips,still,...] [--jobs 2]

Issue 25's first resolution was measured on every 5th frame of the GestureIMT clips, in
tracking mode, as the clips come off their one camera. This scorer asks what a person with
another camera, or a single photo, gets (the split of ``perception_show.py`` holds: dev clips
01-06, held-out 07-12; its painted-object scorer and drawn tissue boxes are reused):

- ``clips``: every frame (``--every``, default 1) of clips 01-12 and the tissue box, tracking;
- ``still``: the still-image path (``Perceiver(video=False)``: ``teachbot perceive IMAGE``, one
  POST /frames) on every ``--still-every``-th frame (default 5) of the same clips;
- ``hutics``: the 12 HuTics photos (hands painted blue, the object green over a dimmed frame;
  the green paint is the object's box): exhibit/present should be show, point a point, with
  the target on the object (IoU >= 0.5); touch is reported, not scored;
- ``perturbed``: "someone else's camera": the clips (every ``--perturb-every``-th frame,
  default 5, tracking) mirrored, at half and double resolution, darker x0.5 and brighter x1.6,
  JPEG quality 30, turned 90 degrees, and letterboxed (black bars top and bottom, a quarter of
  the height); the reference box is the paint's on the unperturbed frame, carried through the
  same geometry;
- ``nonpoint``: the NICO non-pointing clip, every frame, with the same perturbations (point or
  show called: target <= 3%);
- ``time``: raw MediaPipe pose + hands against ``Perceiver.process`` on every frame of clips
  01 and 07 and the tissue box, alternating frame by frame (medians, ratio).

Each (tree, part) is a subprocess of its own (``--worker``); ``--jobs 2`` runs two at a time
(the time part always runs alone, after the rest).

First run, on the unchanged code (0805428 = main, issue 25's third session, 17:28-18:17 UTC,
the parts as separate workers, perturbed every 15th frame; HuTics from a run of the same tree
at 17:27); docs/perception.md has it beside this branch's numbers:

    | measure | 0805428 |
    |---|---|
    | every frame, tracking: dev 01-06 usable | 0.76 |
    | every frame, tracking: held-out 07-12 usable | 0.78 |
    | every frame, tracking: tissue box | 0.94 of 16/19 show |
    | still images: dev 01-06 usable | 0.56 |
    | still images: held-out 07-12 usable | 0.75 |
    | still images: tissue box | 1.00 of 11/19 show |
    | every frame: clip 04 usable | 0.29 |
    | HuTics exhibit: type right / target on the object | 0/3 / 0/3 |
    | HuTics present: type right / target on the object | 0/3 / 0/3 |
    | HuTics point: type right / target on the object | 1/3 / 1/3 |
    | HuTics touch (not scored): called | show none none |
    | perturbed none: dev / held-out usable / tissue | 0.64 / 0.76 / 1.00 of 2/7 show |
    | perturbed mirror: dev / held-out usable / tissue | 0.70 / 0.76 / 1.00 of 2/7 show |
    | perturbed half: dev / held-out usable / tissue | 0.65 / 0.77 / 1.00 of 2/7 show |
    | perturbed double: dev / held-out usable / tissue | 0.62 / 0.76 / 1.00 of 2/7 show |
    | perturbed dark: dev / held-out usable / tissue | 0.00 / 0.01 / 1.00 of 2/7 show |
    | perturbed bright: dev / held-out usable / tissue | 0.72 / 0.76 / 1.00 of 1/7 show |
    | perturbed jpeg30: dev / held-out usable / tissue | 0.55 / 0.73 / 1.00 of 2/7 show |
    | perturbed rot90: dev / held-out usable / tissue | 0.68 / 0.78 / 1.00 of 2/7 show |
    | perturbed letterbox: dev / held-out usable / tissue | 0.70 / 0.76 / 1.00 of 1/7 show |
    | non-pointing none: point or show | 0.024 (4/168) |
    | non-pointing mirror: point or show | 0.024 (4/168) |
    | non-pointing half: point or show | 0.000 (0/168) |
    | non-pointing double: point or show | 0.000 (0/168) |
    | non-pointing dark: point or show | 0.000 (0/168) |
    | non-pointing bright: point or show | 0.054 (9/168) |
    | non-pointing jpeg30: point or show | 0.000 (0/168) |
    | non-pointing rot90: point or show | 0.024 (4/168) |
    | non-pointing letterbox: point or show | 0.000 (0/168) |
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from perception_show import (  # the sibling scorer: one painted-object truth
    CLIPS,
    DATA,
    DEV,
    HELDOUT,
    HERE,
    TISSUE_BOXES,
    _export,
    box_iou,
    paint_box,
)

HUTICS = DATA / "gestureimt" / "hutics_samples"
NONPOINT = DATA / "pointing_nico" / "no_pointing_gestures.avi"
PARTS = ("clips", "still", "hutics", "perturbed", "nonpoint", "time")
Box = tuple[int, int, int, int]


# ---------------------------------------------------------------- perturbations


def _letter_pad(h: int) -> int:
    return h // 8


def perturb(name: str, rgb: np.ndarray) -> np.ndarray:
    """The frame as another camera would give it."""
    import cv2

    if name == "none":
        return rgb
    if name == "mirror":
        return np.ascontiguousarray(rgb[:, ::-1])
    if name == "half":
        return cv2.resize(rgb, None, fx=0.5, fy=0.5, interpolation=cv2.INTER_AREA)
    if name == "double":
        return cv2.resize(rgb, None, fx=2.0, fy=2.0, interpolation=cv2.INTER_LINEAR)
    if name == "dark":
        return cv2.convertScaleAbs(rgb, alpha=0.5)
    if name == "bright":
        return cv2.convertScaleAbs(rgb, alpha=1.6)
    if name == "jpeg30":
        _, enc = cv2.imencode(".jpg", rgb[..., ::-1], [cv2.IMWRITE_JPEG_QUALITY, 30])
        return np.ascontiguousarray(cv2.imdecode(enc, cv2.IMREAD_COLOR)[..., ::-1])
    if name == "rot90":
        return cv2.rotate(rgb, cv2.ROTATE_90_CLOCKWISE)
    if name == "letterbox":
        pad = _letter_pad(rgb.shape[0])
        return cv2.copyMakeBorder(rgb, pad, pad, 0, 0, cv2.BORDER_CONSTANT, value=(0, 0, 0))
    raise ValueError(name)


def perturb_box(name: str, box: Box | None, shape: tuple[int, int]) -> Box | None:
    """The reference box through the same geometry (``shape`` is the original H, W)."""
    if box is None:
        return None
    x, y, w, h = box
    height, width = shape
    if name == "mirror":
        return width - x - w, y, w, h
    if name == "half":
        return x // 2, y // 2, max(1, w // 2), max(1, h // 2)
    if name == "double":
        return 2 * x, 2 * y, 2 * w, 2 * h
    if name == "rot90":  # clockwise: (x, y) -> (H - 1 - y, x)
        return height - y - h, x, h, w
    if name == "letterbox":
        return x, y + _letter_pad(height), w, h
    return box


PERTURBATIONS = (
    "none",
    "mirror",
    "half",
    "double",
    "dark",
    "bright",
    "jpeg30",
    "rot90",
    "letterbox",
)


def green_box(rgb: np.ndarray) -> Box | None:
    """HuTics' painted object: green well above red and blue, its largest parts' box."""
    swapped = rgb[..., [1, 0, 2]]  # green in the red channel: paint_box's own rule
    return paint_box(np.ascontiguousarray(swapped))


# ---------------------------------------------------------------- worker (one tree's code)


def _record(r: Any) -> list[Any]:
    box = list(r.target.box) if r.target is not None else None
    return [str(r.interaction), box, str(getattr(r, "reason", ""))]


def _run_clip(perceiver_cls: Any, read_frames: Any, path: Path, every: int, video: bool,
              name: str = "none", truth: Callable[[np.ndarray], Box | None] = paint_box,
              ) -> list[list[Any]]:  # fmt: skip
    rows = []
    with perceiver_cls(video=video).setup() as p:
        for f in read_frames(path, every=every):
            gt = truth(f.image) if path.stem != "show_tissue_box" else None
            gt = perturb_box(name, gt, f.image.shape[:2])
            frame = perturb(name, f.image)
            if path.stem == "show_tissue_box":
                tb = TISSUE_BOXES.get(f.index)
                gt = perturb_box(name, tb, f.image.shape[:2]) if tb else None
            r = p.process(frame, f.time, f.index) if video else p.process(frame)
            rows.append([f.index, *_record(r), list(gt) if gt else None])
    return rows


def _worker(root: Path, part: str, args: argparse.Namespace) -> dict[str, Any]:
    sys.path.insert(0, str(root))
    from teachbot.perception.vision.frames import read_frames
    from teachbot.perception.vision.perceiver import Perceiver

    names = [*DEV, *HELDOUT, "show_tissue_box"]
    out: dict[str, Any] = {}
    if part == "clips":
        for n in names:
            out[n] = _run_clip(Perceiver, read_frames, CLIPS / f"{n}.mp4", args.every, True)
    elif part == "still":
        for n in names:
            out[n] = _run_clip(Perceiver, read_frames, CLIPS / f"{n}.mp4", args.still_every, False)
    elif part == "hutics":
        import cv2

        with Perceiver(video=False).setup() as p:
            for f in sorted(HUTICS.glob("*.jpg")):
                rgb = cv2.cvtColor(cv2.imread(str(f)), cv2.COLOR_BGR2RGB)
                gt = green_box(rgb)
                out[f.stem] = [*_record(p.process(rgb)), list(gt) if gt else None]
    elif part.startswith("perturbed:"):  # one perturbation a process: MediaPipe's graphs
        pert = part.split(":", 1)[1]  # are not all freed on close, ~100 MB a perceiver
        for n in names:
            out[n] = _run_clip(Perceiver, read_frames, CLIPS / f"{n}.mp4", args.perturb_every,
                               True, pert)  # fmt: skip
    elif part == "nonpoint":
        for pert in PERTURBATIONS:
            with Perceiver(video=True).setup() as p:
                out[pert] = [
                    str(p.process(perturb(pert, f.image), f.time, f.index).interaction)
                    for f in read_frames(NONPOINT)
                ]
    elif part == "time":
        out = _timing(read_frames, Perceiver)
    return out


def _timing(read_frames: Any, perceiver_cls: Any) -> dict[str, float]:
    import mediapipe as mp

    raw_ms: list[float] = []
    our_ms: list[float] = []
    for clip in ("01", "07", "show_tissue_box"):
        frames = [f for f in read_frames(CLIPS / f"{clip}.mp4")]
        raw_hands = mp.solutions.hands.Hands(static_image_mode=False, max_num_hands=2)
        raw_pose = mp.solutions.pose.Pose(static_image_mode=False)
        with perceiver_cls(video=True).setup() as ours:
            for i, f in enumerate(frames):
                for which in (0, 1) if i % 2 == 0 else (1, 0):
                    t0 = time.perf_counter()
                    if which == 0:
                        raw_hands.process(f.image)
                        raw_pose.process(f.image)
                        if i >= 5:
                            raw_ms.append((time.perf_counter() - t0) * 1e3)
                    else:
                        ours.process(f.image, f.time, f.index)
                        if i >= 5:
                            our_ms.append((time.perf_counter() - t0) * 1e3)
        raw_hands.close()
        raw_pose.close()
    raw, our = statistics.median(raw_ms), statistics.median(our_ms)
    return {"frames": len(raw_ms), "raw": raw, "ours": our, "ratio": our / raw}


# ---------------------------------------------------------------- scoring


def usable(rows: list[list[Any]], names: list[str] | None = None) -> tuple[float, int]:
    """Share of frames with the object in view called show with the target on it."""
    scored = [r for r in rows if r[4] is not None]
    good = sum(r[1] == "show" and box_iou(r[2], r[4]) >= 0.5 for r in scored)
    return good / max(1, len(scored)), len(scored)


def tissue(rows: list[list[Any]]) -> str:
    judged = [r for r in rows if r[4] is not None]
    show = [r for r in judged if r[1] == "show"]
    on = sum(box_iou(r[2], r[4]) >= 0.5 for r in show)
    return f"{on / max(1, len(show)):.2f} of {len(show)}/{len(judged)} show"


def _halves(clips: dict[str, list[list[Any]]]) -> tuple[str, str, str]:
    dev = usable([r for n in DEV for r in clips[n]])
    held = usable([r for n in HELDOUT for r in clips[n]])
    return f"**{dev[0]:.2f}**", f"**{held[0]:.2f}**", tissue(clips["show_tissue_box"])


def _hutics(res: dict[str, list[Any]]) -> list[tuple[str, str]]:
    want = {"exhibit": "show", "present": "show", "point": "point"}
    lines = []
    for kind, expected in want.items():
        items = [(k, v) for k, v in res.items() if k.startswith(kind)]
        right = sum(v[0] == expected for _, v in items)
        on = sum(v[0] == expected and box_iou(v[1], v[3]) >= 0.5 for _, v in items)
        lines.append((f"HuTics {kind} ({expected}): type right / target on the object",
                      f"{right}/{len(items)} / {on}/{len(items)}"))  # fmt: skip
    touch = [v[0] for k, v in res.items() if k.startswith("touch")]
    lines.append(("HuTics touch (not scored): called", " ".join(touch)))
    return lines


def _records(where: Path, name: str) -> dict[str, Any]:
    """A tree's records from an earlier run: a ``--json`` file, or worker outputs in a folder
    (``clips.json``, ``perturbed_dark.json``, ...)."""
    if where.is_file():
        found: dict[str, Any] = json.loads(where.read_text())[name]
        found.pop("time", None)
        return found
    out: dict[str, Any] = {}
    for f in sorted(where.glob("*.json")):
        if f.stem.startswith("perturbed_"):
            out.setdefault("perturbed", {})[f.stem.split("_", 1)[1]] = json.loads(f.read_text())
        elif f.stem in PARTS and f.stem != "time":
            out[f.stem] = json.loads(f.read_text())
    return out


def _expand(part: str) -> list[str]:
    return [f"perturbed:{p}" for p in PERTURBATIONS] if part == "perturbed" else [part]


def _run(root: Path, part: str, args: argparse.Namespace) -> Any:
    cmd = [sys.executable, str(Path(__file__).resolve()), "--worker", str(root), "--part", part]
    cmd += ["--every", str(args.every), "--still-every", str(args.still_every)]
    cmd += ["--perturb-every", str(args.perturb_every)]
    env = {**os.environ, "PYTHONPATH": str(root)}
    done = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False)
    if done.returncode != 0:
        raise SystemExit(f"the worker for {root} ({part}) failed:\n{done.stderr[-3000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def _cell(fn: Callable[[Any], str], data: Any) -> str:
    """One tree's cell, or "-" where that tree has no records for it."""
    try:
        return fn(data)
    except (KeyError, TypeError):
        return "-"


def _perturbed_cell(c: dict[str, Any]) -> str:
    dev = usable([x for n in DEV for x in c[n]])[0]
    held = usable([x for n in HELDOUT for x in c[n]])[0]
    return f"{dev:.2f} / {held:.2f} / {tissue(c['show_tissue_box'])}"


def _false_cell(kinds: list[str]) -> str:
    bad = sum(k in ("point", "show") for k in kinds)
    return f"{bad / len(kinds):.3f} ({bad}/{len(kinds)})"


def table(trees: list[tuple[str, dict[str, Any]]]) -> list[str]:
    """The markdown table: a line per measure, a column per tree ("-": not measured)."""
    names = [n for n, _ in trees]
    out = ["| measure | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]

    def line(label: str, fn: Callable[[dict[str, Any]], str]) -> None:
        cells = [_cell(fn, r) for _, r in trees]
        if any(c != "-" for c in cells):
            out.append(f"| {label} | " + " | ".join(cells) + " |")

    for part, what in (("clips", "every frame, tracking"), ("still", "still images")):
        for i, half in enumerate(("dev 01-06 usable", "held-out 07-12 usable", "tissue box")):
            line(f"{what}: {half}", lambda r, p=part, i=i: _halves(r[p])[i])
    line("every frame: clip 04 usable", lambda r: f"{usable(r['clips']['04'])[0]:.2f}")
    for i, kind in enumerate(("exhibit", "present", "point", "touch")):
        label = f"HuTics {kind}" + (" (not scored): called" if kind == "touch" else
                                    ": type right / target on the object")  # fmt: skip
        line(label, lambda r, i=i: _hutics(r["hutics"])[i][1])
    for pert in PERTURBATIONS:
        line(f"perturbed {pert}: dev / held-out usable / tissue",
             lambda r, p=pert: _perturbed_cell(r["perturbed"][p]))  # fmt: skip
    for pert in PERTURBATIONS:
        line(f"non-pointing {pert}: point or show", lambda r, p=pert: _false_cell(r["nonpoint"][p]))
    line("time: raw pose + hands / Perceiver.process, median ms",
         lambda r: f"{r['time']['raw']:.1f} / {r['time']['ours']:.1f}")  # fmt: skip
    line("time: ratio (<= 1.3)", lambda r: f"{r['time']['ratio']:.2f}")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", help="a git revision to measure beside the working tree")
    ap.add_argument("--parts", default=",".join(PARTS), help=f"any of {','.join(PARTS)}")
    ap.add_argument("--every", type=int, default=1)
    ap.add_argument("--still-every", type=int, default=5)
    ap.add_argument("--perturb-every", type=int, default=5)
    ap.add_argument("--jobs", type=int, default=1, help="workers at a time (time runs alone)")
    ap.add_argument("--json", help="write every tree's per-frame records here")
    ap.add_argument("--from-json", help="print the table of records written by --json")
    ap.add_argument(
        "--baseline-records",
        help="the baseline's records (a --json file, or a folder of worker outputs "
        "PART.json) instead of measuring them again; its time part is still measured",
    )
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    ap.add_argument("--part", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    parts = args.parts.split(",")
    bad = [p for p in parts if p not in PARTS]
    if bad or min(args.every, args.still_every, args.perturb_every, args.jobs) < 1:
        print(f"parts are {','.join(PARTS)}; --every, --jobs at least 1", file=sys.stderr)
        return 2
    if args.from_json:
        print("\n".join(table(list(json.loads(Path(args.from_json).read_text()).items()))))
        return 0
    if not (CLIPS / "01.mp4").is_file() or not HUTICS.is_dir():
        print(f"no benchmark data: {CLIPS.parent} (../shared/data) is absent", file=sys.stderr)
        return 2
    if args.worker:
        print(json.dumps(_worker(Path(args.worker), args.part, args)))
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        roots = [(args.baseline, _export(args.baseline, Path(tmp)))] if args.baseline else []
        roots.append(("working tree", HERE))
        results: dict[str, dict[str, Any]] = {name: {} for name, _ in roots}
        if args.baseline and args.baseline_records:
            results[args.baseline] = _records(Path(args.baseline_records), args.baseline)
        expanded = [q for p in parts if p != "time" for q in _expand(p)]
        jobs = [(n, root, p) for p in expanded for n, root in roots]
        jobs = [(n, r, p) for n, r, p in jobs if n != args.baseline or not args.baseline_records]
        with ThreadPoolExecutor(args.jobs) as pool:
            futures = [(n, p, pool.submit(_run, root, p, args)) for n, root, p in jobs]
            for n, p, fut in futures:
                if p.startswith("perturbed:"):
                    results[n].setdefault("perturbed", {})[p.split(":")[1]] = fut.result()
                else:
                    results[n][p] = fut.result()
        if "time" in parts:
            for n, root in roots:
                results[n]["time"] = _run(root, "time", args)
    trees = list(results.items())
    if args.json:
        Path(args.json).write_text(json.dumps(results))
    print(f"clips every {args.every}, stills every {args.still_every}, perturbed every "
          f"{args.perturb_every} frame(s); split dev 01-06, held-out 07-12\n")  # fmt: skip
    print("\n".join(table(trees)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
