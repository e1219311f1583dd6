"""`teachbot serve` under load: 20 concurrent clients x 100 mixed requests against one real
server on 127.0.0.1 (a child process), then every memory change accounted for.

    python benchmarks/bench_service.py [--clients 20] [--requests 100] [--data ../shared/data]
        [--synchronous FULL|NORMAL] [--perceivers 1] [--perceiver-nice 10] [--rate 0]
        [--stream NAME] [--camera]

Each client (its own thread and HTTP connection) runs a seeded mix: text turns (greetings,
"what do you know?", "what is this?"), object views followed by a teach with a label unique
to that request, 640x480 camera frames (gestureimt show_tissue_box.mp4, every 10th frame, in
the clip's order across all clients) through perception: stills, or with ``--stream NAME``
the frames of one camera stream (``POST /frames?stream=NAME``: tracked, as the CLI does),
memory reads (GET /objects), forgets of its own labels, and health checks. With ``--camera``
the frames come instead from one more client, as a robot's camera process sends them: the
clip's frames in order, each posted as soon as the last is answered, for as long as the
clients run (the clients then poll ``GET /state`` where they posted frames).

By default each client sends its next request as soon as the last is answered (a closed loop
with no pause: the server is saturated and the latencies measure its capacity). ``--rate R``
paces every client instead: after an answer it waits for its next Poisson arrival (R a second
per client; a client whose answer came after that arrival sends at once, it never catches up
with a burst), so the server sees about R x clients requests a second below its capacity.
Afterwards:

- errors: any non-2xx answer (a DELETE of a label another turn already took back is 404 by
  design and counted apart), any transport error or timeout;
- lost or doubled changes: every `learn` change the answers reported (and every forget) must
  be in the memory's audit trail exactly once (one event per view learned), and the memory's
  labels must be exactly those learned and not forgotten;
- latency per endpoint (client side, p50/p95), next to the CLI's own per-frame time for the
  same frames (`teachbot perceive`, run before the load on the same machine);
- where an agent call's time went (the answers' ``Server-Timing``): queued behind other turns,
  the turn itself, and the rest (HTTP, the event loop, the client, the network);
- CPU seconds of the server (with its perception workers) and of this client during the load,
  against the wall time x cores (what the closed loop can get out of the machine).

The traffic goes to 127.0.0.1 only; the run is bounded (requests x clients, 120 s a request).
"""

from __future__ import annotations

import argparse
import http.client
import itertools
import json
import os
import random
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any
from urllib.parse import quote, urlencode, urlsplit

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

ADJECTIVES = [
    *("shiny", "wooden", "tiny", "striped", "heavy", "soft", "green", "blue", "spotted"),
    *("plastic", "metal", "paper", "glass", "woolly", "round", "square", "golden", "silver"),
    *("dusty", "old"),
]
NOUNS = [
    *("kettle", "spoon", "ladle", "mug", "bowl", "brush", "torch", "stapler", "pencil"),
    *("eraser", "sponge", "whisk", "teapot", "candle", "basket", "bottle", "hammer", "wrench"),
    *("ruler", "button"),
]
CLIP = Path("gestureimt") / "clips" / "show_tissue_box.mp4"
EVERY = 10


def views(n: int) -> list[bytes]:
    """Object views: noisy coloured squares, one colour per view."""
    rng = np.random.default_rng(0)
    out = []
    for _ in range(n):
        image = np.empty((96, 96, 3), np.int16)
        image[:] = rng.integers(0, 256, 3)
        image += rng.integers(-15, 16, image.shape)
        _, data = cv2.imencode(".png", np.clip(image, 0, 255).astype(np.uint8))
        out.append(data.tobytes())
    return out


def frames(clip: Path, n: int) -> tuple[list[bytes], list[np.ndarray]]:
    """Every EVERY-th frame of the 640x480 clip, as the JPEG bodies clients post."""
    capture = cv2.VideoCapture(str(clip))
    out, images = [], []
    index = 0
    while len(out) < n:
        ok, bgr = capture.read()
        if not ok:
            break
        index += 1
        if (index - 1) % EVERY:
            continue
        if bgr.shape[:2] != (480, 640):
            bgr = cv2.resize(bgr, (640, 480))
        _, jpeg = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, 90])
        out.append(jpeg.tobytes())
        images.append(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB))
    capture.release()
    return out, images


def cli_frame_ms(clip: Path, n: int, env: dict[str, str]) -> list[float]:
    """`teachbot perceive CLIP --every EVERY` on the same frames: its own per-frame time, the
    models and the target search plus, on a frame without a target, the speak-only candidates
    it also finds (as the server's perception does; the first frame, which loads the models,
    left out)."""
    run = subprocess.run(
        [sys.executable, "-m", "teachbot", "perceive", str(clip), "--every", str(EVERY),
         "--max-frames", str(n + 1)],
        capture_output=True, text=True, check=True, cwd=ROOT, env=env,
    )  # fmt: skip
    records = [json.loads(line) for line in run.stdout.splitlines() if line.startswith("{")]
    return [r["ms"] + r.get("candidates_ms", 0.0) for r in records[1:]]


def static_frame_ms(images: list[np.ndarray]) -> list[float]:
    """The server's own per-frame perception (one frame at a time, no tracking) with no load."""
    from teachbot.perception.vision.perceiver import Perceiver

    with Perceiver(video=False) as perceiver:
        perceiver.process(images[0], 0.0)
        out = []
        for i, image in enumerate(images * 2):
            t0 = time.perf_counter()
            perceiver.process(image, float(i))
            out.append((time.perf_counter() - t0) * 1e3)
    return out


def cpu_seconds(pid: int) -> float:
    """User + system CPU of a process and its descendants so far (Linux /proc)."""
    total = 0.0
    tick = os.sysconf("SC_CLK_TCK")
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        total += (int(fields[11]) + int(fields[12])) / tick
        for task in Path(f"/proc/{pid}/task").iterdir():
            for child in (task / "children").read_text().split():
                total += cpu_seconds(int(child))
    except (OSError, IndexError, ValueError):
        pass
    return total


_dumps = json.dumps  # LeanClient.request takes a ``json=`` argument, as httpx does


class Answer:
    """The parts of an HTTP answer the benchmark reads."""

    def __init__(self, status: int, body: bytes, headers: dict[str, str]) -> None:
        self.status_code = status
        self.content = body
        self.headers = headers

    @property
    def text(self) -> str:
        return self.content.decode("utf-8", "replace")

    def json(self) -> Any:
        return json.loads(self.content)


class LeanClient:
    """One keep-alive HTTP/1.1 connection (the standard library's ``http.client``).

    The load generator shares the 2 cores with the server, so it must cost little: httpx took
    2.0 ms of client CPU per request here, this 0.8 ms. A connection idle for longer than
    :data:`IDLE` is opened afresh before the next request (uvicorn closes idle keep-alive
    connections after 5 s, and a request sent on a closed one never reached the server: it
    is not retried, since a POST must not be sent twice)."""

    IDLE = 4.0

    def __init__(self, url: str, timeout: float) -> None:
        parts = urlsplit(url)
        self.host, self.port = parts.hostname or "127.0.0.1", parts.port or 80
        self.timeout = timeout
        self._conn: http.client.HTTPConnection | None = None
        self._last = 0.0

    def request(
        self,
        method: str,
        path: str,
        *,
        json: object = None,
        content: bytes | None = None,
        headers: dict[str, str] | None = None,
        params: dict[str, str] | None = None,
    ) -> Answer:
        head = dict(headers or {})
        body = content
        if json is not None:
            body = _dumps(json).encode()
            head["content-type"] = "application/json"
        if params:
            path = f"{path}?{urlencode(params)}"
        if self._conn is not None and time.perf_counter() - self._last > self.IDLE:
            self.close()
        if self._conn is None:
            self._conn = http.client.HTTPConnection(self.host, self.port, timeout=self.timeout)
        try:
            self._conn.request(method, path, body=body, headers=head)
            response = self._conn.getresponse()
            data = response.read()
        except BaseException:
            self.close()  # the next request opens a new connection
            raise
        finally:
            self._last = time.perf_counter()
        return Answer(response.status, data, {k.lower(): v for k, v in response.getheaders()})

    def get(self, path: str) -> Answer:
        return self.request("GET", path)

    def post(self, path: str, **kw: Any) -> Answer:
        return self.request("POST", path, **kw)

    def close(self) -> None:
        if self._conn is not None:
            self._conn.close()
            self._conn = None

    def __enter__(self) -> LeanClient:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def server_timing(response: Answer) -> dict[str, float]:
    """``Server-Timing: queue;dur=1.2, agent;dur=3.4`` -> {"queue": 1.2, "agent": 3.4}."""
    out = {}
    for part in response.headers.get("server-timing", "").split(","):
        name, _, dur = part.strip().partition(";dur=")
        if dur:
            out[name] = float(dur)
    return out


def pct(values: list[float], q: float) -> float:
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clients", type=int, default=20)
    parser.add_argument("--requests", type=int, default=100)
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    parser.add_argument("--perceivers", type=int, default=1)
    parser.add_argument("--perceiver-nice", type=int, default=10)
    parser.add_argument(
        "--camera",
        action="store_true",
        help="the frames come from one more client, the robot's camera, in the clip's order, "
        "one after the other; the clients' frame share polls GET /state instead",
    )
    parser.add_argument(
        "--stream",
        default=None,
        help="post the frames as this camera stream (tracked) instead of stills",
    )
    parser.add_argument("--rate", type=float, default=0.0,
                        help="per-client requests/s, Poisson (0: closed loop)")  # fmt: skip
    parser.add_argument("--synchronous", choices=("FULL", "NORMAL"), default="FULL",
                        help="the memory's memory.synchronous (FULL: the default)")  # fmt: skip
    args = parser.parse_args()
    if not (1 <= args.clients <= 64 and 1 <= args.requests <= 1000):
        raise SystemExit("--clients 1..64, --requests 1..1000 (a bounded load)")
    if not 0 <= args.rate <= 1000:
        raise SystemExit("--rate 0..1000 requests a second per client (0: closed loop)")

    tmp = Path(tempfile.mkdtemp(prefix="teachbot-bench-service-"))
    env = {**os.environ, "TEACHBOT_CACHE_DIR": str(tmp / "cache"), "XDG_DATA_HOME": str(tmp)}
    clip = args.data / CLIP
    if not clip.is_file():
        raise SystemExit(f"needs {clip} (../shared/data); give --data")
    frame_bytes, images = frames(clip, 12)
    cli_ms = cli_frame_ms(clip, len(images), env)
    alone_ms = static_frame_ms(images)
    view_bytes = views(64)
    memory = tmp / "memory.sqlite"
    config = tmp / "teachbot.yaml"
    config.write_text(f"memory:\n  synchronous: {args.synchronous}\n")
    proc = subprocess.Popen(
        [sys.executable, "-m", "teachbot", "--config", str(config), "serve", "--port", "0",
         "--memory", str(memory), "--perceivers", str(args.perceivers),
         "--perceiver-nice", str(args.perceiver_nice)],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=ROOT, env=env,
    )  # fmt: skip
    assert proc.stdout is not None
    url = json.loads(proc.stdout.readline())["url"]

    latencies: dict[str, list[float]] = defaultdict(list)
    split: dict[str, dict[str, list[float]]] = defaultdict(lambda: defaultdict(list))
    errors: list[str] = []
    not_found = Counter()
    reported_learns: Counter[str] = Counter()
    reported_forgets: Counter[str] = Counter()
    deleted: list[str] = []
    lock = threading.Lock()
    frame_server_ms: list[float] = []
    frame_by_target: dict[bool, list[float]] = defaultdict(list)  # perception ms, target found?
    frame_kinds: Counter[str] = Counter()  # perceived frames' interaction (+ target found)
    seen_frame_ms: list[float] = []  # POST /frames answers whose frame was perceived
    dropped_frame_ms: list[float] = []  # ... and those dropped (perception busy)

    def record(kind: str, ms: float, response: Answer | None, problem: str = "") -> None:
        with lock:
            latencies[kind].append(ms)
            if response is None:
                errors.append(f"{kind}: {problem}")
                return
            if kind == "DELETE /objects/{label}" and response.status_code == 404:
                not_found[kind] += 1
                return
            if response.status_code >= 300:
                errors.append(f"{kind}: {response.status_code} {response.text[:120]}")
                return
            timing = server_timing(response)
            if timing:
                for name, value in timing.items():
                    split[kind][name].append(value)
                split[kind]["rest"].append(ms - sum(timing.values()))
            body = response.json()
            if isinstance(body, dict):
                for change in body.get("changes", []):
                    if change["op"] == "learn":  # one audit event per view learned
                        reported_learns[change["label"]] += change["views"]
                    elif change["op"] == "forget":
                        reported_forgets[change["label"]] += 1
                if kind.startswith("POST /frames") and body.get("perception"):
                    frame_server_ms.append(body["perception"]["ms"])
                    found = body["perception"]["target"] is not None
                    frame_by_target[found].append(body["perception"]["ms"])
                    seen = body["perception"]["interaction"]
                    frame_kinds[seen + (" + target" if found else "")] += 1
                    seen_frame_ms.append(ms)
                if body.get("dropped"):
                    dropped_frame_ms.append(ms)
                if "forgot" in body:
                    reported_forgets[body["forgot"]] += 1
                    deleted.append(body["forgot"])

    def request(client: LeanClient, kind: str, method: str, path: str, **kw: Any) -> None:
        t0 = time.perf_counter()
        try:
            r = client.request(method, path, **kw)
        except (OSError, http.client.HTTPException) as exc:
            record(kind, (time.perf_counter() - t0) * 1e3, None, repr(exc))
            return
        record(kind, (time.perf_counter() - t0) * 1e3, r)

    stream = {"stream": args.stream} if args.stream else None

    def post_frame(client: LeanClient, frame: bytes) -> None:
        request(client, "POST /frames (640x480)", "POST", "/frames", content=frame,
                params=stream, headers={"content-type": "image/jpeg"})  # fmt: skip

    with LeanClient(url, timeout=120) as warm:  # load the models once
        for params in (stream, None):
            warm.post("/frames", content=frame_bytes[0], params=params,
                      headers={"content-type": "image/jpeg"})  # fmt: skip
        warm.post("/utterances", json={"text": "hello"})

    frame_order = itertools.count()  # the clip's frames in order, whichever client posts

    def client_run(number: int) -> None:
        rng = random.Random(number)
        mine: list[str] = []
        taught = 0
        due = time.perf_counter()
        with LeanClient(url, timeout=120) as client:
            for _ in range(args.requests):
                if args.rate:
                    due = max(due, time.perf_counter()) + rng.expovariate(args.rate)
                    time.sleep(max(0.0, due - time.perf_counter()))
                roll = rng.random()
                if roll < 0.30:
                    text = rng.choice(["hello", "what do you know?", "thanks", "what is this?"])
                    request(client, "POST /utterances (text)", "POST", "/utterances",
                            json={"text": text})  # fmt: skip
                elif roll < 0.50:
                    request(client, "POST /views", "POST", "/views",
                            params={"interaction": rng.choice(["show", "point"])},
                            content=rng.choice(view_bytes),
                            headers={"content-type": "image/png"})  # fmt: skip
                    label = f"{ADJECTIVES[number % 20]} {NOUNS[taught % 20]} {taught // 20 + 1}"
                    label = label.removesuffix(" 1")
                    taught += 1
                    mine.append(label)
                    request(client, "POST /utterances (text)", "POST", "/utterances",
                            json={"text": f"this is the {label}"})  # fmt: skip
                elif roll < 0.62 and args.camera:
                    request(client, "GET /state", "GET", "/state")
                elif roll < 0.62:
                    with lock:
                        frame = frame_bytes[next(frame_order) % len(frame_bytes)]
                    post_frame(client, frame)
                elif roll < 0.88:
                    request(client, "GET /objects", "GET", "/objects")
                elif roll < 0.95 and mine:
                    label = mine.pop(rng.randrange(len(mine)))
                    request(client, "DELETE /objects/{label}", "DELETE", f"/objects/{quote(label)}")
                else:
                    request(client, "GET /health", "GET", "/health")

    t0 = time.perf_counter()
    cpu0 = cpu_seconds(proc.pid), time.process_time()
    done = threading.Event()

    def camera_run() -> None:
        """The robot's camera: the clip's frames in order, each as soon as the last is
        answered, for as long as the clients run."""
        with LeanClient(url, timeout=120) as client:
            for index in itertools.count():
                if done.is_set():
                    break
                post_frame(client, frame_bytes[index % len(frame_bytes)])

    threads = [threading.Thread(target=client_run, args=(i,)) for i in range(args.clients)]
    camera = threading.Thread(target=camera_run) if args.camera else None
    for t in [*threads, *([camera] if camera else [])]:
        t.start()
    for t in threads:
        t.join()
    done.set()
    if camera is not None:
        camera.join()
    wall = time.perf_counter() - t0
    server_cpu = cpu_seconds(proc.pid) - cpu0[0]
    client_cpu = time.process_time() - cpu0[1]
    with LeanClient(url, timeout=60) as client:
        served_objects = {o["label"]: o["views"] for o in client.get("/objects").json()}
    proc.terminate()
    proc.wait(60)

    from teachbot.memory.store import MemoryStore

    with MemoryStore.open(memory, read_only=True) as store:
        events = store.events()
        labels = set(store.labels())
        per_label = store.stats().per_label
    learned_events = Counter(e.label for e in events if e.op == "learn")
    forget_events = Counter(e.label for e in events if e.op == "forget")
    # every label learned and not forgotten since (labels are unique per teach request)
    expected_labels = set(reported_learns) - set(deleted)
    lost = sum((reported_learns - learned_events).values())
    doubled = sum((learned_events - reported_learns).values())
    lost_forgets = sum((reported_forgets - forget_events).values())
    doubled_forgets = sum((forget_events - reported_forgets).values())
    labels_ok = labels == expected_labels and served_objects == per_label

    total = sum(len(v) for v in latencies.values())
    print(f"teachbot serve under load: {args.clients} clients x {args.requests} requests "
          f"({total} requests in {wall:.1f} s, {total / wall:.0f} req/s), 127.0.0.1, "
          f"{os.cpu_count()} cores, perceivers={args.perceivers}, "
          f"perceiver nice {args.perceiver_nice}, "
          f"frames as {'stream ' + repr(args.stream) if args.stream else 'stills'}"
          f"{' from one camera client' if args.camera else ''}, "
          f"synchronous={args.synchronous}, "
          + (f"paced: {args.rate:g} req/s per client, {args.rate * args.clients:g} offered"
             if args.rate else "closed loop"))  # fmt: skip
    print()
    print("| endpoint | n | p50 ms | p95 ms | max ms |")
    print("|---|---:|---:|---:|---:|")
    for kind in sorted(latencies):
        v = latencies[kind]
        print(f"| {kind} | {len(v)} | {pct(v, 0.5):.1f} | {pct(v, 0.95):.1f} | {max(v):.1f} |")
    print()
    print("where an agent call's time went (Server-Timing), ms p50 / p95:")
    print()
    print("| endpoint | body decoded | perception (its process) | queued behind turns | "
          "the turn | the rest (HTTP, loop, client) |")  # fmt: skip
    print("|---|---:|---:|---:|---:|---:|")
    for kind in sorted(split):
        parts = split[kind]
        cells = [f"{pct(parts[n], 0.5):.1f} / {pct(parts[n], 0.95):.1f}" if parts[n] else "-"
                 for n in ("decode", "perceive", "queue", "agent", "rest")]  # fmt: skip
        print(f"| {kind} | {' | '.join(cells)} |")
    busy = sum(sum(p["agent"]) for k, p in split.items() if not k.startswith("POST /frames"))
    busy /= 1e3
    print()
    print(f"the agent's thread ran these calls {busy:.1f} s of the {wall:.1f} s "
          f"({100 * busy / wall:.0f}% busy; frames' turns and the ticks not counted)")  # fmt: skip
    print()
    cores = os.cpu_count() or 1
    print(f"CPU during the load: server {server_cpu:.1f} s (with its perception workers), "
          f"this client {client_cpu:.1f} s, of {wall * cores:.1f} core-seconds "
          f"({wall:.1f} s x {cores} cores); load average {os.getloadavg()[0]:.1f}")  # fmt: skip
    print()
    cli = statistics.median(cli_ms)
    alone = statistics.median(alone_ms)
    frame_p95 = pct(seen_frame_ms, 0.95)
    print(
        f"per 640x480 frame, same frames, before the load: `teachbot perceive CLIP --every "
        f"{EVERY}` median {cli:.1f} ms, p95 {pct(cli_ms, 0.95):.1f} ms (tracking mode); one "
        f"frame at a time as a still (no load) median {alone:.1f} ms, "
        f"p95 {pct(alone_ms, 0.95):.1f} ms"
    )
    waited = [total - own for total, own in zip(seen_frame_ms, frame_server_ms, strict=True)]
    print(
        f"perceived frames under load: perception alone (its own clock) p50 "
        f"{pct(frame_server_ms, 0.5):.1f} / p95 {pct(frame_server_ms, 0.95):.1f} ms; the rest "
        f"(waiting for the perceiver, the turn, HTTP) p50 {pct(waited, 0.5):.1f} / p95 "
        f"{pct(waited, 0.95):.1f} ms"
    )
    print(
        "... of which frames with a target p50 / p95 "
        f"{pct(frame_by_target[True], 0.5):.1f} / {pct(frame_by_target[True], 0.95):.1f} ms "
        f"({len(frame_by_target[True])}), without "
        f"{pct(frame_by_target[False], 0.5):.1f} / {pct(frame_by_target[False], 0.95):.1f} ms "
        f"({len(frame_by_target[False])}); interactions: "
        + ", ".join(f"{k} {n}" for k, n in sorted(frame_kinds.items()))
    )
    print(
        f"POST /frames: {len(seen_frame_ms)} perceived (p50 {pct(seen_frame_ms, 0.5):.1f} ms, "
        f"p95 {frame_p95:.1f} ms), {len(dropped_frame_ms)} dropped, perception busy "
        f"(answered in p50 {pct(dropped_frame_ms, 0.5):.1f} ms)"
    )
    print(
        f"perceived frame p95 under load / CLI per-frame median: {frame_p95 / cli:.2f}x "
        f"(target <= 1.5x); / CLI per-frame p95: {frame_p95 / pct(cli_ms, 0.95):.2f}x; / the "
        f"still perception alone: {frame_p95 / alone:.2f}x"
    )
    all_p95 = pct(latencies["POST /frames (640x480)"], 0.95)
    print(
        f"every POST /frames answer, dropped ones counted: p95 {all_p95:.1f} ms, "
        f"{all_p95 / cli:.2f}x the CLI; perception alone under load p95 / CLI: "
        f"{pct(frame_server_ms, 0.95) / cli:.2f}x"
    )
    text_p95 = pct(latencies["POST /utterances (text)"], 0.95)
    print(f"text turn p95: {text_p95:.1f} ms (target <= 50 ms)")
    print()
    print(f"errors: {len(errors)}; DELETE of a label already gone (404 by design): "
          f"{not_found['DELETE /objects/{label}']}")  # fmt: skip
    for line in errors[:10]:
        print(f"  {line}")
    print(
        f"memory changes reported: {sum(reported_learns.values())} learns, "
        f"{sum(reported_forgets.values())} forgets; audit trail: "
        f"{sum(learned_events.values())} learns, {sum(forget_events.values())} forgets"
    )
    print(
        f"lost: {lost} learns, {lost_forgets} forgets; doubled: {doubled} learns, "
        f"{doubled_forgets} forgets; labels match: {labels_ok} ({len(labels)} objects)"
    )
    ok = not errors and not (lost or doubled or lost_forgets or doubled_forgets) and labels_ok
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
