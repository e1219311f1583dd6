"""The first request after ``teachbot serve`` prints its start line, against the tenth (issue 26).

    python benchmarks/bench_startup.py [--data ../shared/data] [--repeat 10]

Two servers, one after the other on the same machine: ``serve --no-preload`` (the models load
on first use, the old behaviour) and ``serve`` (``--preload``, the default: the perception
models and the recogniser load, and run once on a blank input, before the start line). For
each, as soon as the start line is printed: ``--repeat`` camera frames (pointing_nico frame0..,
stills through perception) one after another, then ``--repeat`` WAV utterances (flite's "this
is a red cup", through the configured recogniser); the time of each answer at the client.
A third mode adds ``--warm-frame`` (pointing_nico frame16, not one of the frames measured):
the landmark models first run on the first person they see, which a blank frame is not.
Each mode's server is started ``--runs`` times, in turn with the others. Printed (medians over
the runs): the first, the median of the rest and the tenth, and first / tenth (target <= 1.5),
plus the seconds from the process start to its start line (what preloading costs).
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


def run(mode: list[str], frames: list[bytes], wav: bytes, home: Path) -> dict[str, object]:
    env = {**os.environ, "XDG_DATA_HOME": str(home / "data"), "TEACHBOT_CACHE_DIR": str(home)}
    memory = home / f"memory-{time.monotonic_ns()}.sqlite"
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, "-m", "teachbot", "serve", "--port", "0", "--memory", str(memory),
         *mode],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=ROOT, env=env,
    )  # fmt: skip
    assert proc.stdout is not None
    line = proc.stdout.readline()
    started = time.perf_counter() - t0
    url = json.loads(line)["url"]
    times: dict[str, list[float]] = {"frame": [], "wav": []}
    try:
        with httpx.Client(base_url=url, timeout=120) as client:
            for frame in frames:
                t = time.perf_counter()
                r = client.post("/frames", content=frame, headers={"content-type": "image/jpeg"})
                r.raise_for_status()
                times["frame"].append(time.perf_counter() - t)
            for _ in frames:
                t = time.perf_counter()
                r = client.post("/utterances", content=wav, headers={"content-type": "audio/wav"})
                r.raise_for_status()
                times["wav"].append(time.perf_counter() - t)
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.wait(60)
    return {"started": started, **times}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    parser.add_argument("--repeat", type=int, default=10)
    parser.add_argument("--runs", type=int, default=3, help="servers started per mode")
    args = parser.parse_args()
    folder = args.data / "pointing_nico" / "frames"
    if not folder.is_dir():
        raise SystemExit(f"no {folder}: give --data (the shared data folder)")
    if not shutil.which("flite"):
        raise SystemExit("needs flite (apt install flite)")
    frames = [(folder / f"frame{i}.jpg").read_bytes() for i in range(args.repeat)]
    home = Path(tempfile.mkdtemp(prefix="bench-startup-"))
    wav_path = home / "cup.wav"
    subprocess.run(["flite", "-voice", "slt", "-t", "this is a red cup", "-o", str(wav_path)],
                   check=True)  # fmt: skip
    wav = wav_path.read_bytes()
    modes = {
        "--no-preload": ["--no-preload"],
        "--preload": ["--preload"],
        "--preload --warm-frame": ["--preload", "--warm-frame", str(folder / "frame16.jpg")],
    }
    print(f"{args.runs} servers per mode, started in turn; medians over them\n")
    print("| serve | start line s | request | first ms | median of the rest ms | tenth ms "
          "| first / tenth |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    results: dict[str, list[dict[str, object]]] = {name: [] for name in modes}
    for _ in range(args.runs):
        for name, mode in modes.items():
            results[name].append(run(mode, frames, wav, home))
    for name, outs in results.items():
        started = statistics.median(float(o["started"]) for o in outs)  # type: ignore[arg-type]
        for kind in ("frame", "wav"):
            series = [o[kind] for o in outs]
            first = statistics.median(ts[0] for ts in series)  # type: ignore[index]
            rest = statistics.median(statistics.median(ts[1:]) for ts in series)  # type: ignore[index]
            last = statistics.median(ts[-1] for ts in series)  # type: ignore[index]
            ratio = statistics.median(ts[0] / ts[-1] for ts in series)  # type: ignore[index]
            print(f"| {name} | {started:.1f} | {kind} | {first * 1e3:.0f} | {rest * 1e3:.0f} | "
                  f"{last * 1e3:.0f} | {ratio:.2f} |")  # fmt: skip
    shutil.rmtree(home, ignore_errors=True)


if __name__ == "__main__":
    main()
