"""Front-end conformance (issue 22): one timeline of words and gestures, driven through each
front end as a person would use it, and the memory it leaves read back from the session log.

Each driver takes a timeline (``tests/data/timelines.yaml``) and a work folder and returns the
session-log records of the run; :func:`outcome` turns them into what is compared across front
ends: the memory left (label -> views) and the invariant's problems.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from teachbot.agent.harness.invariant import check_memory_log, memory_content
from teachbot.agent.session_log import read_log

ROOT = Path(__file__).resolve().parents[1]
VIEWS = ROOT / "scenarios" / "views"
TIMELINES = Path(__file__).resolve().parent / "data" / "timelines.yaml"
#: A newcomer's rhythms, held out when written (their first run in the header); driven through
#: the front ends with a scripted clock only, as some of them take half a minute.
RHYTHMS = Path(__file__).resolve().parent / "data" / "timelines_rhythms.yaml"


@dataclass(frozen=True)
class Event:
    at: float
    say: str | None = None
    kind: str | None = None  # show | point
    view: str | None = None  # a file in scenarios/views
    restart: bool = False


@dataclass(frozen=True)
class Timeline:
    name: str
    events: tuple[Event, ...]
    memory: dict[str, list[str]]
    meaning: dict[str, list[str]]

    def meant(self) -> Callable[[str], frozenset[str]]:
        """What the person meant by each view: the labels the expected memory gives it."""

        def names(source: str) -> frozenset[str]:
            name = Path(source.split("@", 1)[0]).name
            return frozenset(label for label, views in self.meaning.items() if name in views)

        return names


def load_timelines(path: Path = TIMELINES) -> list[Timeline]:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    out = []
    for entry in data["timelines"]:
        events = []
        for e in entry["events"]:
            kind = "show" if "show" in e else "point" if "point" in e else None
            events.append(
                Event(
                    float(e["at"]),
                    e.get("say"),
                    kind,
                    e.get(kind) if kind else None,
                    bool(e.get("restart", False)),
                )
            )
        memory = {label: sorted(views) for label, views in (entry.get("memory") or {}).items()}
        meant = entry.get("meant")
        meaning = {k: sorted(v) for k, v in meant.items()} if meant is not None else memory
        out.append(Timeline(entry["name"], tuple(events), memory, meaning))
    return out


@dataclass
class Outcome:
    memory: dict[str, list[str]]
    """What the robot knows at the end: label -> view file names."""
    problems: list[str]
    """The session-log invariant's complaints."""
    changes: list[tuple[str, str, str | None, tuple[str, ...]]]
    """Every memory change in order: (op, label, old label, view file names)."""


def outcome(records: Sequence[dict[str, Any]], timeline: Timeline) -> Outcome:
    changes = [
        (c["op"], c["label"], c.get("old_label"), tuple(Path(v).name for v in c.get("views", [])))
        for r in records
        for d in r.get("decisions", [])
        for c in d.get("changes", [])
    ]
    return Outcome(memory_content(records), check_memory_log(records, timeline.meant()), changes)


# -- the scenario front end ---------------------------------------------------------------


def run_scenario_front(timeline: Timeline, work: Path) -> list[dict[str, Any]]:
    """The timeline as a scenario (one turn per event, ``wait`` for the time between)."""
    from teachbot.agent.harness.scenario import Scenario, Turn, run_scenario
    from teachbot.perception.events import InteractionKind

    turns = []
    restart = False
    for number, event in enumerate(timeline.events, 1):
        if event.restart:
            restart = True
            continue
        # the runner starts a turn's words 0.1 s after the turn's time
        at = event.at - 0.1 if event.say is not None else event.at
        turns.append(
            Turn(
                line=number,
                say=event.say,
                interaction=InteractionKind(event.kind) if event.kind else None,
                views=(str(VIEWS / event.view),) if event.view else (),
                restart=restart,
                at=max(0.0, at),
            )
        )
        restart = False
    scenario = Scenario(
        path=work / f"{timeline.name}.yaml", name=timeline.name, turns=tuple(turns), turn_gap=0.0
    )
    work.mkdir(parents=True, exist_ok=True)
    result = run_scenario(scenario, log_dir=work)
    if result.status == "skipped":
        raise RuntimeError(f"scenario skipped: {result.reason}")
    return read_log(work / f"{timeline.name}.jsonl")


# -- chat (piped: the script's clock) -----------------------------------------------------


def chat_script(events: Sequence[Event]) -> str:
    """The events as ``teachbot chat`` lines, each put at its time with ``/at``."""
    lines = []
    for event in events:
        lines.append(f"/at {event.at}")
        if event.view is not None:
            lines.append(f"/{event.kind} {VIEWS / event.view}")
        if event.say is not None:
            lines.append(event.say)
    return "\n".join(lines) + "\n"


def run_chat_front(timeline: Timeline, work: Path) -> list[dict[str, Any]]:
    """``teachbot chat`` as a child process per robot run (a restart is a new process on the
    same memory), its session log read back."""
    work.mkdir(parents=True, exist_ok=True)
    memory, log = work / "memory.sqlite", work / "chat.jsonl"
    parts: list[list[Event]] = [[]]
    for event in timeline.events:
        if event.restart:
            parts.append([])
        else:
            parts[-1].append(event)
    for part in parts:
        argv = ["chat", "--memory", str(memory), "--log", str(log)]
        done = _teachbot(argv, work, chat_script(part))
        if done.returncode != 0:
            raise RuntimeError(f"teachbot chat failed: {done.stderr}")
    return read_log(log)


def _env(work: Path) -> dict[str, str]:
    import os

    return {
        **os.environ,
        "TEACHBOT_CACHE_DIR": str(work / "cache"),
        "XDG_DATA_HOME": str(work / "data"),
    }


def _teachbot(argv: list[str], work: Path, stdin: str) -> Any:
    import subprocess
    import sys

    return subprocess.run(
        [sys.executable, "-m", "teachbot", *argv],
        input=stdin,
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=_env(work),
        timeout=300,
    )


# -- the HTTP service, and Wyoming beside it ----------------------------------------------


class _Server:
    """``teachbot serve`` as a child process (a real uvicorn), logging to ``log``."""

    def __init__(self, work: Path, log: Path, wyoming: bool = False) -> None:
        import json
        import subprocess
        import sys

        work.mkdir(parents=True, exist_ok=True)
        config = work / "serve.yaml"
        config.write_text(f"session:\n  log: {log}\n", encoding="utf-8")
        extra = ["--wyoming", "tcp://127.0.0.1:0"] if wyoming else []
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "teachbot", "serve", "--port", "0", "--config", str(config),
             "--memory", str(work / "memory.sqlite"), *extra],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=ROOT,
            env=_env(work),
        )  # fmt: skip
        assert self.proc.stdout is not None
        line = self.proc.stdout.readline()
        if not line:
            raise RuntimeError(f"teachbot serve exited with {self.proc.wait()} before serving")
        started = json.loads(line)
        self.url: str = started["url"]
        self.wyoming: str | None = started.get("wyoming")

    def now(self) -> float:
        import httpx

        return float(httpx.get(f"{self.url}/state", timeout=30).json()["now"])

    def view(self, event: Event, at: float | None) -> None:
        import httpx

        params: dict[str, Any] = {"interaction": event.kind}
        if at is not None:
            params["time"] = at
        assert event.view is not None
        r = httpx.post(
            f"{self.url}/views",
            params=params,
            content=(VIEWS / event.view).read_bytes(),
            headers={"content-type": "image/png"},
            timeout=60,
        )
        r.raise_for_status()

    def say(self, text: str, at: float | None) -> None:
        import httpx

        body: dict[str, Any] = {"text": text}
        if at is not None:
            body["time"] = at
        httpx.post(f"{self.url}/utterances", json=body, timeout=60).raise_for_status()

    def stop(self) -> None:
        import signal

        self.proc.send_signal(signal.SIGTERM)
        # uvicorn ends a graceful shutdown by re-raising the signal it caught
        if self.proc.wait(60) not in (0, -signal.SIGTERM):
            raise RuntimeError(f"teachbot serve exited with {self.proc.returncode}")


def run_http_front(timeline: Timeline, work: Path) -> list[dict[str, Any]]:
    """Every event posted to a real ``teachbot serve`` stamped with its time (``time``: the
    service's session clock, as a robot stamps what it captures); a restart is a new process."""
    from teachbot.agent.session.driver import speech_seconds

    log = work / "serve.jsonl"
    server = _Server(work, log)
    base = server.now()
    posted: list[list[str]] = [[]]
    try:
        for _, event in _arrivals(timeline):  # words arrive when they end, as a voice's do
            if event.restart:
                server.stop()
                server = _Server(work, log)
                base = server.now() - event.at
                posted.append([])
            elif event.view is not None:
                server.view(event, base + event.at)
                posted[-1].append(event.view)
            if event.say is not None:  # the words end a while after they start
                server.say(event.say, base + event.at + speech_seconds(event.say))
    finally:
        server.stop()
    return _named(read_log(log), posted)


def _named(records: list[dict[str, Any]], posted: list[list[str]]) -> list[dict[str, Any]]:
    """The service names a posted view ``view-N`` (its N-th, per run): the file it was."""
    import json

    text, run = [], -1
    for record in records:
        if record.get("type") == "session":
            run += 1
        line = json.dumps(record)
        names = posted[run] if 0 <= run < len(posted) else []
        for n in range(len(names), 0, -1):
            line = line.replace(f'"view-{n}"', json.dumps(str(VIEWS / names[n - 1])))
        text.append(json.loads(line))
    return text


def _arrivals(timeline: Timeline) -> list[tuple[float, Event]]:
    """The events in the order a robot receives them: words when they end."""
    from teachbot.agent.session.driver import speech_seconds

    steps = [
        (e.at + (speech_seconds(e.say) if e.say is not None else 0.0), e) for e in timeline.events
    ]
    return sorted(steps, key=lambda step: step[0])


def run_wyoming_front(timeline: Timeline, work: Path) -> list[dict[str, Any]]:
    """``teachbot serve --wyoming``: the words as Wyoming transcripts (a voice pipeline), the
    views posted to HTTP (the robot's camera), both on the wall clock, in real time."""
    import asyncio
    import time

    from wyoming.asr import Transcript
    from wyoming.client import AsyncTcpClient

    async def transcript(uri: str, text: str) -> None:
        host, port = uri.removeprefix("tcp://").rsplit(":", 1)
        async with AsyncTcpClient(host, int(port)) as client:
            await client.write_event(Transcript(text=text).event())
            answer = await client.read_event()
            if answer is None or answer.type not in ("handled", "not-handled"):
                raise RuntimeError(f"Wyoming answered {answer}")

    log = work / "serve.jsonl"
    server = _Server(work, log, wyoming=True)
    start = time.monotonic()
    posted: list[list[str]] = [[]]
    try:
        for when, event in _arrivals(timeline):
            time.sleep(max(0.0, start + when - time.monotonic()))
            if event.restart:
                server.stop()
                server = _Server(work, log, wyoming=True)
                start = time.monotonic() - when
                posted.append([])
            elif event.view is not None:
                server.view(event, None)
                posted[-1].append(event.view)
            if event.say is not None:
                assert server.wyoming is not None
                asyncio.run(transcript(server.wyoming, event.say))
    finally:
        server.stop()
    return _named(read_log(log), posted)


# -- a session log replayed ---------------------------------------------------------------


def run_replay_front(timeline: Timeline, work: Path) -> list[dict[str, Any]]:
    """The scenario front end's session log through ``teachbot replay --log`` (a fresh agent),
    and the replay's own log read back."""
    scenario_log = run_scenario_front(timeline, work / "scenario")
    replayed = work / "replay.jsonl"
    log = work / "source.jsonl"
    log.write_text(
        "".join(__import__("json").dumps(r) + "\n" for r in scenario_log), encoding="utf-8"
    )
    done = _teachbot(["replay", "--log", str(log), "--record", str(replayed)], work, "")
    if done.returncode != 0:
        raise RuntimeError(f"teachbot replay failed: {done.stderr}")
    return read_log(replayed)


FRONTS: dict[str, Callable[[Timeline, Path], list[dict[str, Any]]]] = {
    "scenario": run_scenario_front,
    "chat": run_chat_front,
    "http": run_http_front,
    "wyoming+http": run_wyoming_front,
    "replay": run_replay_front,
}
