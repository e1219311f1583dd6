"""The first request after ``teachbot serve`` prints its start line, against the tenth (issue 26).

    python benchmarks/bench_startup.py [--data ../shared/data] [--runs 5] [--sets nico,tissue]
        [--modes no-preload,preload,warm-frame] [--code DIR]
    python benchmarks/bench_startup.py --perceiver [--runs 3]

Servers started one after another on the same machine, in turn: ``serve --no-preload`` (the
models load on first use, the old behaviour), ``serve`` (``--preload``, the default) and
``serve --warm-frame IMAGE`` (one of the robot's own frames with a person in it: pointing_nico
frame16, not one of the frames measured); ``--code DIR`` adds ``serve`` run from another
checkout (e.g. ``git archive`` of an older commit), in turn with the others. For each server,
as soon as the start line is printed: ten camera frames one after another (stills through
perception), then ten WAV
utterances (flite's "this is a red cup", through the configured recogniser); the time of each
answer at the client, and its ``Server-Timing`` parts. The tenth frame is the first frame's
image again, so first / tenth compares the same work cold and warm (different images take
different times: 100-400 ms here). Frame sets: ``nico`` (pointing_nico frames 0-8, a person
pointing at blocks; then frame0) and ``tissue`` (gestureimt show_tissue_box.mp4 frames 40, 45,
..., 80, a tissue box held up in both hands; then frame 40).

``--perceiver`` looks inside one perception process instead (no server): a fresh Perceiver
warmed three ways (the models on a blank frame only; that frame also through the speak-only
candidate search, as the preload before issue 26's warm-up did; ``warmup.warm_perceiver``,
the drawn scene), then the set's first frame six times; the first frame's CPU time beyond
the median of the other five, each way ``--runs`` times in fresh processes.

Printed, per mode and set (medians over the runs, with the runs' lowest and highest first /
tenth): the first, the median of the rest and the tenth, first / tenth (target <= 1.5), and
the seconds from the process start to its start line (what preloading costs); then where the
first request's extra time goes (each ``Server-Timing`` part, first against tenth).

First run, on the code before the warm-up of issue 26's last gap (models warmed on a blank
frame only), ``--runs 4 --modes preload,warm-frame``, load average 7-10 (the other helpers'
jobs beside it): wall time, first / tenth, median (lowest-highest) of the runs; CPU of the
server and its perception process, first / tenth:

    | serve | set | first / tenth, wall | CPU first / tenth | CPU ms first, tenth |
    | --preload | nico | 1.47 (0.84-1.95) | 1.09 (1.02-1.44) | 119, 106 |
    | --preload | tissue | 1.41 (0.55-2.49) | 1.16 (1.12-1.31) | 101, 86 |
    | --preload | WAV | 0.91-1.42 | 0.97-1.32 | 199-220, 168-207 |
    | --warm-frame | nico | 1.50 (1.10-2.47) | 1.04 (0.97-1.20) | 113, 107 |
    | --warm-frame | tissue | 1.62 (1.18-6.32) | 1.20 (1.11-1.37) | 103, 87 |

(first decode 14-20 ms against 3-8 ms the tenth). The final numbers: docs/embedding.md,
"Start-up".
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[1]
MODES = {
    "no-preload": ["--no-preload"],
    "preload": ["--preload"],
    "warm-frame": ["--preload", "--warm-frame", "{data}/pointing_nico/frames/frame16.jpg"],
}


def timing(header: str | None) -> dict[str, float]:
    """``Server-Timing: a;dur=1.5, b;dur=2`` -> {"a": 1.5, "b": 2.0}."""
    parts: dict[str, float] = {}
    for item in (header or "").split(","):
        name, _, rest = item.strip().partition(";dur=")
        if rest:
            parts[name] = float(rest)
    return parts


def cpu_ns(root: int) -> int:
    """CPU time (ns) the server and every process under it have used: the perception worker
    too (each thread's run time from ``/proc/PID/task/TID/schedstat``). Unlike wall time it
    does not move with what else the machine runs, so first / tenth in CPU says what the
    first request pays for itself."""
    parents: dict[int, int] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            parents[int(entry.name)] = int(stat.rpartition(")")[2].split()[1])
    family, todo = set(), [root]
    while todo:
        pid = todo.pop()
        family.add(pid)
        todo += [child for child, parent in parents.items() if parent == pid]
    total = 0
    for pid in family:
        for task in Path(f"/proc/{pid}/task").glob("*"):
            try:
                total += int((task / "schedstat").read_text().split()[0])
            except (OSError, ValueError, IndexError):
                continue
    return total


def run(
    mode: list[str], frames: list[bytes], wav: bytes, home: Path, code: Path = ROOT
) -> dict[str, object]:
    env = {**os.environ, "XDG_DATA_HOME": str(home / "data"), "TEACHBOT_CACHE_DIR": str(home)}
    memory = home / f"memory-{time.monotonic_ns()}.sqlite"
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, "-m", "teachbot", "serve", "--port", "0", "--memory", str(memory),
         *mode],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=code, env=env,
    )  # fmt: skip
    if proc.stdout is None:
        raise RuntimeError("no stdout from serve")
    line = proc.stdout.readline()
    started = time.perf_counter() - t0
    url = json.loads(line)["url"]
    out: dict[str, list[tuple[float, dict[str, float]]]] = {"frame": [], "wav": []}
    cpu: dict[str, list[float]] = {"frame": [], "wav": []}
    try:
        with httpx.Client(base_url=url, timeout=120) as client:
            for kind, bodies, route, ctype in (
                ("frame", frames, "/frames", "image/jpeg"),
                ("wav", [wav] * len(frames), "/utterances", "audio/wav"),
            ):
                for body in bodies:
                    before = cpu_ns(proc.pid)
                    t = time.perf_counter()
                    r = client.post(route, content=body, headers={"content-type": ctype})
                    r.raise_for_status()
                    out[kind].append(
                        (time.perf_counter() - t, timing(r.headers.get("server-timing")))
                    )
                    cpu[kind].append((cpu_ns(proc.pid) - before) / 1e9)
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.wait(60)
    return {"started": started, **out, "cpu": cpu}


def frame_set(name: str, data: Path) -> list[bytes]:
    """Ten JPEG frames; the tenth is the first again."""
    if name == "nico":
        folder = data / "pointing_nico" / "frames"
        frames = [(folder / f"frame{i}.jpg").read_bytes() for i in range(9)]
    elif name == "tissue":
        import cv2

        capture = cv2.VideoCapture(str(data / "gestureimt" / "clips" / "show_tissue_box.mp4"))
        frames, n = [], 0
        while len(frames) < 9:
            ok, bgr = capture.read()
            if not ok:
                raise SystemExit("show_tissue_box.mp4 is shorter than expected")
            if n >= 40 and n % 5 == 0:
                frames.append(cv2.imencode(".jpg", bgr)[1].tobytes())
            n += 1
        capture.release()
    else:
        raise SystemExit(f"unknown frame set {name!r} (nico, tissue)")
    return [*frames, frames[0]]


def one_perceiver(warm: str, name: str, data: Path) -> float:
    """In this process: the first frame's CPU ms beyond the median of the next five, after
    warming a fresh Perceiver ``warm``'s way (``models``, ``blank``, ``scene``)."""
    import cv2
    import numpy as np

    from teachbot.agent.service.warmup import warm_perceiver
    from teachbot.perception.vision.perceiver import Perceiver

    perceiver = Perceiver(video=False).setup()
    blank = np.zeros((480, 640, 3), np.uint8)
    if warm == "models":
        perceiver.process(blank, 0.0)
    elif warm == "blank":
        perceiver.interaction_event(perceiver.process(blank, 0.0), blank, "warm")
    else:
        warm_perceiver(perceiver)
    jpeg = np.frombuffer(frame_set(name, data)[0], np.uint8)
    frame = cv2.cvtColor(cv2.imdecode(jpeg, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
    cpu = []
    for _ in range(6):
        t = time.process_time()
        perceiver.interaction_event(perceiver.process(frame, 0.0), frame, "x")
        cpu.append((time.process_time() - t) * 1e3)
    perceiver.close()
    return cpu[0] - statistics.median(cpu[1:])


def perceiver_table(data: Path, runs: int) -> None:
    print(f"first frame's CPU ms beyond the next five's median, {runs} fresh processes each\n")
    print("| warmed with | set | runs | median |\n|---|---|---|---|")
    for warm in ("models", "blank", "scene"):
        for name in ("nico", "tissue"):
            extra = []
            for _ in range(runs):
                out = subprocess.run(
                    [sys.executable, __file__, "--data", str(data), "--one", warm, name],
                    capture_output=True, text=True, cwd=ROOT, check=True,
                    env={**os.environ, "PYTHONPATH": str(ROOT)},  # this checkout's teachbot
                )  # fmt: skip
                extra.append(float(out.stdout.split()[-1]))
            shown = ", ".join(f"{e:+.0f}" for e in extra)
            print(f"| {warm} | {name} | {shown} | {statistics.median(extra):+.0f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    parser.add_argument("--runs", type=int, default=5, help="servers started per mode and set")
    parser.add_argument("--sets", default="nico,tissue")
    parser.add_argument("--modes", default=",".join(MODES))
    parser.add_argument("--code", type=Path, help="also run serve (preload) from this checkout")
    parser.add_argument("--perceiver", action="store_true", help="one perception process")
    parser.add_argument("--one", nargs=2, metavar=("WARM", "SET"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(one_perceiver(args.one[0], args.one[1], args.data))
        return
    if not (args.data / "pointing_nico" / "frames").is_dir():
        raise SystemExit(f"no {args.data}/pointing_nico/frames: give --data (the shared data)")
    if args.perceiver:
        perceiver_table(args.data, args.runs)
        return
    if not shutil.which("flite"):
        raise SystemExit("needs flite (apt install flite)")
    modes = {m: [a.format(data=args.data) for a in MODES[m]] for m in args.modes.split(",")}
    codes = {m: ROOT for m in modes}
    if args.code is not None:
        modes["preload, --code"] = ["--preload"]
        codes["preload, --code"] = args.code
    sets = {name: frame_set(name, args.data) for name in args.sets.split(",")}
    home = Path(tempfile.mkdtemp(prefix="bench-startup-"))
    wav_path = home / "cup.wav"
    subprocess.run(["flite", "-voice", "slt", "-t", "this is a red cup", "-o", str(wav_path)],
                   check=True)  # fmt: skip
    wav = wav_path.read_bytes()
    results: dict[tuple[str, str], list[dict[str, object]]] = {
        (m, s): [] for m in modes for s in sets
    }
    for _ in range(args.runs):
        for (mode, name), outs in results.items():
            outs.append(run(modes[mode], sets[name], wav, home, codes[mode]))
    print(f"{args.runs} servers per mode and set, started in turn; medians over them\n")
    print("| serve | set | start line s | request | first ms | rest ms | tenth ms "
          "| first / tenth (lowest-highest) |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    parts: list[str] = []
    for (mode, name), outs in results.items():
        started = statistics.median(float(o["started"]) for o in outs)  # type: ignore[arg-type]
        for kind in ("frame", "wav"):
            series: list[list[tuple[float, dict[str, float]]]] = [o[kind] for o in outs]  # type: ignore[misc]
            first = statistics.median(ts[0][0] for ts in series)
            rest = statistics.median(statistics.median(t for t, _ in ts[1:]) for ts in series)
            last = statistics.median(ts[-1][0] for ts in series)
            ratios = [ts[0][0] / ts[-1][0] for ts in series]
            spread = f"{min(ratios):.2f}-{max(ratios):.2f}"
            print(f"| {mode} | {name if kind == 'frame' else '-'} | {started:.1f} | {kind} | "
                  f"{first * 1e3:.0f} | {rest * 1e3:.0f} | {last * 1e3:.0f} | "
                  f"{statistics.median(ratios):.2f} ({spread}) |")  # fmt: skip
            keys = sorted({k for ts in series for k in ts[0][1]})
            split = ", ".join(
                f"{k} {statistics.median(ts[0][1].get(k, 0.0) for ts in series):.0f}"
                f"/{statistics.median(ts[-1][1].get(k, 0.0) for ts in series):.0f}"
                for k in keys
            )
            cpus: list[list[float]] = [o["cpu"][kind] for o in outs]  # type: ignore[index]
            cpu_ratios = [c[0] / c[-1] for c in cpus if c[-1] > 0]
            cpu_first = statistics.median(c[0] for c in cpus) * 1e3
            cpu_last = statistics.median(c[-1] for c in cpus) * 1e3
            parts.append(
                f"| {mode} | {name if kind == 'frame' else '-'} | {kind} | {cpu_first:.0f} | "
                f"{cpu_last:.0f} | {statistics.median(cpu_ratios):.2f} "
                f"({min(cpu_ratios):.2f}-{max(cpu_ratios):.2f}) | {split} |"
            )
    print("\nCPU of the server and its perception process, and Server-Timing, first / tenth "
          "request, ms (medians over the runs):\n")  # fmt: skip
    print("| serve | set | request | CPU first | CPU tenth | CPU first / tenth | Server-Timing "
          "first/tenth |\n|---|---|---|---|---|---|---|")  # fmt: skip
    print("\n".join(parts))
    shutil.rmtree(home, ignore_errors=True)


if __name__ == "__main__":
    main()
