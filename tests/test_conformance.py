"""Front-end conformance (issue 22): the same words and gestures at the same times, through
chat, scenario, the HTTP service, Wyoming beside HTTP, and a replayed session log, make the
same memory changes, and every memory change names the views the person meant.

The timelines are tests/data/timelines.yaml (written before the pairing rule changed; their
first-run numbers are in its header). Every front end is driven for real: ``teachbot chat`` and
``teachbot replay`` as child processes, ``teachbot serve`` (uvicorn) and its Wyoming server over
TCP; Wyoming's words and views come on the wall clock, in real time.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.conformance import FRONTS, RHYTHMS, Outcome, Timeline, load_timelines, outcome

TIMELINES = load_timelines()
RHYTHM_TIMELINES = load_timelines(RHYTHMS)
_SCENARIO: dict[str, Outcome] = {}


def _reference(timeline: Timeline, tmp_path: Path) -> Outcome:
    """The scenario front end's outcome: what every other front end must match change by change."""
    if timeline.name not in _SCENARIO:
        work = tmp_path / "reference"
        _SCENARIO[timeline.name] = outcome(FRONTS["scenario"](timeline, work), timeline)
    return _SCENARIO[timeline.name]


@pytest.mark.parametrize("timeline", TIMELINES, ids=[t.name for t in TIMELINES])
@pytest.mark.parametrize(
    "front",
    [
        "scenario",
        "chat",
        "replay",
        pytest.param("http", marks=pytest.mark.slow),
        pytest.param("wyoming+http", marks=pytest.mark.slow),
    ],
)
def test_every_front_end_learns_what_the_person_meant(
    front: str, timeline: Timeline, tmp_path: Path
) -> None:
    if front in ("http", "wyoming+http"):
        pytest.importorskip(
            "uvicorn", reason="needs the service extra (pip install -e '.[service]')"
        )
    if front == "wyoming+http":
        pytest.importorskip("wyoming", reason="needs wyoming (pip install -e '.[service]')")
    got = outcome(FRONTS[front](timeline, tmp_path / front), timeline)
    assert got.problems == [], f"{front}: the invariant: {got.problems}"
    assert got.memory == timeline.memory, f"{front}: the memory left"
    assert got.changes == _reference(timeline, tmp_path).changes, f"{front}: the changes"


@pytest.mark.parametrize("timeline", RHYTHM_TIMELINES, ids=[t.name for t in RHYTHM_TIMELINES])
@pytest.mark.parametrize("front", ["scenario", "chat"])
def test_a_newcomer_s_rhythms_teach_what_they_meant(
    front: str, timeline: Timeline, tmp_path: Path
) -> None:
    got = outcome(FRONTS[front](timeline, tmp_path / front), timeline)
    assert got.problems == [], f"{front}: the invariant: {got.problems}"
    assert got.memory == timeline.memory, f"{front}: the memory left"
