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


def load_timelines() -> list[Timeline]:
    data = yaml.safe_load(TIMELINES.read_text(encoding="utf-8"))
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
    problems: list[str]


def outcome(records: Sequence[dict[str, Any]], timeline: Timeline) -> Outcome:
    return Outcome(memory_content(records), check_memory_log(records, timeline.meant()))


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
    result = run_scenario(scenario, log_dir=work)
    if result.status == "skipped":
        raise RuntimeError(f"scenario skipped: {result.reason}")
    return read_log(work / f"{timeline.name}.jsonl")
