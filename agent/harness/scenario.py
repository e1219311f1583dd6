"""Scripted scenarios: YAML transcripts of a teaching session, run against a real agent.

The format is docs/interfaces.md's (``name``, ``turns`` with ``say``, ``interaction``, ``view`` and
``expect``), extended without renaming:

- top level: ``requires`` (paths that must exist, else the scenario is skipped: real data in
  ``../shared``), ``config`` (a teachbot config file), ``seed``, ``turn_gap`` (seconds between
  turns, default 2), ``description``;
- turns: ``views`` (several views of the target), ``candidates`` (objects in view with no
  gesture: speak-only teaching), ``wait`` (let seconds pass: timeouts), ``restart`` (stop the
  agent and start a new one on the same memory), ``note``; ``frame`` goes through perception
  (body, hands, interaction type, target patch), so it takes no ``interaction``;
- top level ``objects``: what the person means by each view, ``{name: [file or folder,
  ...]}`` (a view may carry several names; a name with ``[]`` must never be learned). It
  feeds the session-log invariant (:func:`check_memory_log`), checked on every run: every
  memory change names exactly the views the person meant. Without ``objects`` a view's
  identity comes from its file (``obj045/`` folders, ``views/mug_2.png``) and the check is
  that no label ever holds views of two different objects;
- expect: ``label`` (the parsed name), ``state`` (the machine's state after the turn),
  ``mode`` (fusion's decision), ``learned`` (labels learned this turn), ``error`` (a regex
  the turn's input error must match), ``no_reply`` (true: the robot stays silent),
  ``interaction`` (what perception reported for a frame).

Every key is checked when the file is read; errors name the file and line.
"""

from __future__ import annotations

import re
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from teachbot.agent.config import ConfigError, TeachbotConfig, load_config, read_yaml
from teachbot.agent.core import Agent, TurnResult
from teachbot.agent.harness.invariant import _meant, check_memory_log, view_identity
from teachbot.agent.session.driver import TurnDriver
from teachbot.common import TeachbotError
from teachbot.memory.store import copy_memory_file
from teachbot.perception.events import InteractionKind, ObjectView

__all__ = [
    "Scenario",
    "ScenarioError",
    "ScenarioResult",
    "Turn",
    "check_memory_log",
    "load_scenario",
    "run_scenario",
    "scenario_files",
    "view_identity",
]

_TOP_KEYS = {
    "name",
    "turns",
    "memory",
    "requires",
    "config",
    "seed",
    "turn_gap",
    "description",
    "objects",
}
_TURN_KEYS = {
    "say",
    "audio",
    "interaction",
    "view",
    "views",
    "candidates",
    "frame",
    "wait",
    "at",
    "restart",
    "expect",
    "note",
}
_EXPECT_KEYS = {
    "intent",
    "label",
    "reply",
    "knows",
    "not_knows",
    "answer",
    "state",
    "mode",
    "learned",
    "error",
    "no_reply",
    "interaction",
}
_MISSING = object()


class ScenarioError(TeachbotError, ValueError):
    """A scenario file that cannot be run; the message starts with ``file:line:``."""


@dataclass(frozen=True)
class Turn:
    """One scripted turn."""

    line: int
    """Its line in the file."""
    say: str | None = None
    """The words, as text."""
    interaction: InteractionKind | None = None
    """What the detector reports with it."""
    views: tuple[str, ...] = ()
    """Image files of the object the gesture selects (or the candidates in view)."""
    wait: float | None = None
    """Seconds to let pass before anything else (timeouts fire)."""
    restart: bool = False
    """Stop the agent and start a new one on the same memory before the turn."""
    expect: dict[str, Any] = field(default_factory=dict)
    """What must hold after the turn."""
    frame: str | None = None
    """A whole camera frame: perception finds the interaction and the target."""
    audio: str | None = None
    """A WAV file of the words: it goes through the speech recogniser instead of ``say``."""
    at: float | None = None
    """The turn's session time (seconds; never before the previous turn's). Turns with a time
    follow the clock alone: a silent turn is no pause (without ``at``, a turn comes
    ``turn_gap`` after the last, and one without words lets the claim horizon pass)."""


@dataclass(frozen=True)
class Scenario:
    """A scenario file, read and checked."""

    path: Path
    """The file."""
    name: str
    """Its name."""
    turns: tuple[Turn, ...]
    """The turns in order."""
    memory: Path | None = None
    """A memory file to start from (copied, never changed); None: empty."""
    requires: tuple[Path, ...] = ()
    """Paths that must exist, else the scenario is skipped."""
    config: Path | None = None
    """A teachbot config file for the agent."""
    seed: int = 0
    """The reply seed."""
    turn_gap: float = 2.0
    """Seconds between turns."""
    objects: tuple[tuple[str, str], ...] | None = None
    """(name, file or folder): what the person means by each view; None: from the files."""

    @property
    def missing(self) -> list[Path]:
        return [p for p in self.requires if not p.exists()]


@dataclass
class ScenarioResult:
    """How one scenario went."""

    name: str
    """The scenario's name."""
    path: str
    """Its file."""
    status: str = "passed"
    """passed | failed | skipped."""
    failures: list[str] = field(default_factory=list)
    """One line per failed expectation: ``file:line: turn N: ...``."""
    turns: list[dict[str, Any]] = field(default_factory=list)
    """Per turn: what was said, understood, answered and replied."""
    reason: str | None = None
    """Why it was skipped."""

    def as_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "path": self.path,
            "status": self.status,
            "failures": self.failures,
            "reason": self.reason,
            "turns": self.turns,
        }


# -- reading ------------------------------------------------------------------------------


def _where(path: Path, data: Any, key: str | None = None) -> str:
    lines = getattr(data, "lines", {})
    line = lines.get(key) if key is not None else None
    return f"{path}:{line or getattr(data, 'line', 1)}"


def _check_keys(path: Path, data: Any, allowed: set[str], what: str) -> None:
    for key in data:
        if key not in allowed:
            known = ", ".join(sorted(allowed))
            raise ScenarioError(f"{_where(path, data, key)}: unknown {what} key {key!r} ({known})")


def _text(path: Path, data: Any, key: str) -> str:
    value = data[key]
    if not isinstance(value, str):
        raise ScenarioError(f"{_where(path, data, key)}: {key} must be text, got {value!r}")
    return value


#: The longest ``wait:`` a scenario may ask for (a day: dialogue timeouts are seconds).
MAX_WAIT = 86_400.0


def _number(path: Path, data: Any, key: str, low: float = 0.0, high: float = MAX_WAIT) -> float:
    value = data[key]
    # compared before float(): a 400-digit integer is no float (OverflowError), nor is NaN a wait
    if isinstance(value, bool) or not isinstance(value, int | float) or not low <= value <= high:
        shown = repr(value) if len(repr(value)) <= 40 else f"{repr(value)[:40]}..."
        raise ScenarioError(
            f"{_where(path, data, key)}: {key} must be a number from {low:g} to {high:g}, "
            f"got {shown}"
        )
    return float(value)


def _paths(path: Path, data: Any, key: str) -> tuple[str, ...]:
    value = data[key]
    items = [value] if isinstance(value, str) else value
    if not isinstance(items, list) or not items or not all(isinstance(v, str) for v in items):
        raise ScenarioError(f"{_where(path, data, key)}: {key} must be a file or a list of files")
    return tuple(str((path.parent / v).resolve()) if v else v for v in items)


def _labels(path: Path, data: Any, key: str) -> list[str]:
    value = data[key]
    items = [value] if isinstance(value, str) else value
    if not isinstance(items, list) or not all(isinstance(v, str) for v in items):
        raise ScenarioError(f"{_where(path, data, key)}: {key} must be a label or a list")
    return list(items)


def _expect(path: Path, data: Any) -> dict[str, Any]:
    if not isinstance(data, dict):
        raise ScenarioError(f"{_where(path, data)}: expect must be a mapping")
    _check_keys(path, data, _EXPECT_KEYS, "expect")
    out: dict[str, Any] = {}
    for key, value in data.items():
        where = _where(path, data, key)
        if key in ("knows", "not_knows", "learned"):
            out[key] = _labels(path, data, key)
        elif key in ("reply", "error"):
            if not isinstance(value, str):
                raise ScenarioError(f"{where}: {key} must be a regular expression")
            try:
                out[key] = re.compile(value, re.IGNORECASE)
            except re.error as exc:
                raise ScenarioError(f"{where}: bad regular expression ({exc})") from None
        elif key == "no_reply":
            if not isinstance(value, bool):
                raise ScenarioError(f"{where}: no_reply must be true or false")
            out[key] = value
        elif key in ("answer", "label"):
            if value is not None and not isinstance(value, str):
                raise ScenarioError(f"{where}: {key} must be a label or null")
            out[key] = value
        else:
            if not isinstance(value, str):
                raise ScenarioError(f"{where}: {key} must be text")
            out[key] = value
    from teachbot.dialogue.conversation import STATES
    from teachbot.dialogue.fusion import Mode
    from teachbot.dialogue.understanding import Intent

    for key, allowed in (
        ("interaction", [str(k) for k in InteractionKind]),
        ("intent", [str(i) for i in Intent]),
        ("state", STATES),
        ("mode", [str(m) for m in Mode]),
    ):
        if key in out and out[key] not in allowed:
            raise ScenarioError(
                f"{_where(path, data, key)}: {key} {out[key]!r} is not one of {', '.join(allowed)}"
            )
    return out


def _turn(path: Path, data: Any, number: int) -> Turn:
    if not isinstance(data, dict):
        raise ScenarioError(f"{path}:{getattr(data, 'line', '?')}: turn {number} must be a mapping")
    _check_keys(path, data, _TURN_KEYS, "turn")
    line = getattr(data, "line", 0)
    say = _text(path, data, "say") if "say" in data else None
    audio = None
    if "audio" in data:
        if say is not None:
            raise ScenarioError(f"{_where(path, data, 'audio')}: give say or audio, not both")
        audio = _paths(path, data, "audio")[0]
    views: tuple[str, ...] = ()
    given = [k for k in ("view", "views", "candidates", "frame") if k in data]
    if len(given) > 1:
        where = _where(path, data, given[1])
        raise ScenarioError(f"{where}: give one of view, views, candidates, frame")
    if given:
        views = _paths(path, data, given[0])
    frame = _paths(path, data, "frame")[0] if "frame" in data else None
    if frame is not None and "interaction" in data:
        raise ScenarioError(
            f"{_where(path, data, 'interaction')}: with a frame, perception decides the "
            "interaction (check it with expect: {interaction: ...})"
        )
    kind: InteractionKind | None = None
    if "interaction" in data:
        value = data["interaction"]
        try:
            kind = InteractionKind(value)
        except ValueError:
            raise ScenarioError(
                f"{_where(path, data, 'interaction')}: interaction {value!r} is not one of "
                "point, show, speak, none"
            ) from None
    elif given and frame is None:
        kind = InteractionKind.SPEAK if given[0] == "candidates" else InteractionKind.SHOW
    if given and given[0] == "candidates" and kind not in (InteractionKind.SPEAK, None):
        raise ScenarioError(
            f"{_where(path, data, 'candidates')}: candidates go with interaction speak"
        )
    wait = _number(path, data, "wait") if "wait" in data else None
    at = _number(path, data, "at") if "at" in data else None
    if at is not None and wait is not None:
        raise ScenarioError(f"{_where(path, data, 'at')}: give at or wait, not both")
    restart = bool(data.get("restart", False))
    if "restart" in data and not isinstance(data["restart"], bool):
        raise ScenarioError(f"{_where(path, data, 'restart')}: restart must be true or false")
    nothing = say is None and audio is None and kind is None and frame is None
    if nothing and wait is None and at is None and not restart:
        raise ScenarioError(
            f"{path}:{line}: turn {number} does nothing (give say, audio, view, wait or restart)"
        )
    expect = _expect(path, data["expect"]) if "expect" in data else {}
    if frame is not None:
        views = ()
    return Turn(line, say, kind, views, wait, restart, expect, frame, audio, at)


def load_scenario(path: str | Path) -> Scenario:
    """Read and check one scenario file."""
    path = Path(path)
    try:
        data = read_yaml(path, "scenario file")
    except ConfigError as exc:
        raise ScenarioError(str(exc)) from None
    if not isinstance(data, dict):
        raise ScenarioError(f"{path}:1: a scenario is a mapping with name and turns")
    _check_keys(path, data, _TOP_KEYS, "scenario")
    for key in ("name", "turns"):
        if key not in data:
            raise ScenarioError(f"{path}:1: a scenario needs {key!r}")
    name = _text(path, data, "name")
    turns_data = data["turns"]
    if not isinstance(turns_data, list) or not turns_data:
        raise ScenarioError(f"{_where(path, data, 'turns')}: turns must be a non-empty list")
    turns = tuple(_turn(path, t, i) for i, t in enumerate(turns_data, 1))
    memory = Path(_paths(path, data, "memory")[0]) if "memory" in data else None
    requires = tuple(Path(p) for p in _paths(path, data, "requires")) if "requires" in data else ()
    config = Path(_paths(path, data, "config")[0]) if "config" in data else None
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise ScenarioError(f"{_where(path, data, 'seed')}: seed must be an integer")
    gap = _number(path, data, "turn_gap", 0.0) if "turn_gap" in data else 2.0
    if "description" in data:
        _text(path, data, "description")
    objects = _objects(path, data) if "objects" in data else None
    return Scenario(path, name, turns, memory, requires, config, seed, gap, objects)


def _objects(path: Path, data: Any) -> tuple[tuple[str, str], ...]:
    value = data["objects"]
    if not isinstance(value, dict):
        raise ScenarioError(f"{_where(path, data, 'objects')}: objects must map names to files")
    out: list[tuple[str, str]] = []
    for label, files in value.items():
        items = [files] if isinstance(files, str) else files
        if not isinstance(label, str) or not isinstance(items, list):
            raise ScenarioError(f"{_where(path, data, 'objects')}: {label!r}: a list of files")
        for item in items:
            if not isinstance(item, str) or not item:
                raise ScenarioError(f"{_where(path, data, 'objects')}: {label!r}: {item!r}")
            out.append((label, str((path.parent / item).resolve())))
        if not items:
            out.append((label, ""))
    return tuple(out)


def scenario_files(paths: Sequence[str | Path]) -> list[Path]:
    """The scenario files named, folders searched recursively (sorted)."""
    files: list[Path] = []
    for name in paths:
        path = Path(name)
        if path.is_dir():
            files.extend(sorted(p for p in path.rglob("*.yaml") if p.is_file()))
        else:
            files.append(path)
    return files


# -- the session-log invariant -------------------------------------------------------------

# -- running ------------------------------------------------------------------------------


def _make_agent(config: TeachbotConfig, memory: Path, log: Path | None) -> Agent:
    return Agent(config, memory_path=memory, log_path=log).setup()


def run_scenario(
    scenario: Scenario,
    *,
    config: TeachbotConfig | None = None,
    log_dir: str | Path | None = None,
) -> ScenarioResult:
    """Run one scenario on a fresh temporary memory (or a copy of the one it names)."""
    result = ScenarioResult(scenario.name, str(scenario.path))
    missing = scenario.missing
    if missing:
        result.status = "skipped"
        result.reason = f"missing {missing[0]}"
        return result
    if scenario.config is not None:
        try:
            config = load_config(scenario.config)
        except ConfigError as exc:
            raise ScenarioError(str(exc)) from None
    config = config or TeachbotConfig()
    config = _with_seed(config, scenario.seed)
    with tempfile.TemporaryDirectory(prefix="teachbot-scenario-") as tmp:
        log = (
            Path(log_dir) / f"{scenario.path.stem}.jsonl"
            if log_dir is not None
            else Path(tmp) / "session.jsonl"
        )
        memory = Path(tmp) / "memory.sqlite"
        if scenario.memory is not None:
            if not scenario.memory.is_file():
                raise ScenarioError(f"{scenario.path}: memory file {scenario.memory} not found")
            copy_memory_file(scenario.memory, memory)  # the backup API: WAL content too
        driver = TurnDriver(_make_agent(config, memory, log))
        listener: Any = None
        try:
            now = 0.0
            for number, turn in enumerate(scenario.turns, 1):
                if turn.restart:
                    if listener is not None and listener.transcriber is not None:
                        listener.transcriber.close()
                    driver.agent.close()
                    driver = TurnDriver(_make_agent(config, memory, log))
                    driver.advance(now)
                    listener = None
                results: list[TurnResult] = []
                if turn.wait is not None or turn.at is not None:
                    now = max(now, turn.at) if turn.at is not None else now + (turn.wait or 0.0)
                    ticked = driver.tick(now)
                    if ticked is not None:
                        results.append(ticked)
                # With words in the same turn the person is speaking while they gesture.
                speaking = turn.say is not None or turn.audio is not None
                if turn.frame is not None:
                    results.append(_see_frame(driver, turn.frame, now, speaking))
                elif turn.interaction is not None:
                    views = tuple(ObjectView(v) for v in turn.views)
                    results.append(driver.show(turn.interaction, views, now, speaking))
                if turn.say is not None:
                    results.append(driver.hear(driver.utterance(turn.say, start=now + 0.1)))
                if turn.audio is not None:
                    if listener is None:
                        listener = _Listener(driver)
                    results.extend(listener.hear(turn.audio, now + 0.1))
                if not speaking and turn.at is None:
                    # a turn without words: the person stays silent until no words can claim
                    # the gestures it holds (the dialogue's claim horizon)
                    paused = driver.pause()
                    if paused is not None:
                        results.append(paused)
                    now = max(now, driver.now())
                _check_turn(scenario, number, turn, results, driver.agent, result)
                now += scenario.turn_gap
            driver.pause()  # the session ends as chat's does: held gestures are settled
        finally:
            if listener is not None and listener.transcriber is not None:
                listener.transcriber.close()
            driver.agent.close()
        if log.is_file():
            from teachbot.agent.session_log import read_log

            meant = _meant(scenario.objects) if scenario.objects is not None else None
            for problem in check_memory_log(read_log(log), meant):
                result.failures.append(f"{scenario.path}: invariant: {problem}")
    if result.failures:
        result.status = "failed"
    return result


class _Listener:
    """``audio:`` turns: the agent's own recogniser, kept across turns as in a session."""

    def __init__(self, driver: TurnDriver) -> None:
        self.driver = driver
        self.agent = driver.agent
        self.transcriber: Any = None
        self.fed = 0.0  # seconds of audio the transcriber has had (its clock)

    def hear(self, path: str, start: float) -> list[TurnResult]:
        from teachbot.perception.speech import SAMPLE_RATE, AudioError, read_audio

        try:
            audio = read_audio(path)
            if self.transcriber is None:
                self.transcriber = self.agent.make_transcriber()
        except AudioError as exc:
            return [TurnResult("utterance", start, errors=(str(exc),))]
        stream = np.concatenate([audio, np.zeros(SAMPLE_RATE, np.int16)])  # let it end
        shift = start - self.fed
        self.fed += stream.size / SAMPLE_RATE
        step = SAMPLE_RATE // 10
        events = [
            e
            for i in range(0, stream.size, step)
            for e in self.transcriber.feed(stream[i : i + step])
        ]
        events += list(self.transcriber.flush())
        results = []
        for event in events:
            if event.final:
                results.append(self.driver.hear(event.utterance.shifted(shift)))
        if not results:
            results.append(TurnResult("utterance", start, errors=(f"{path}: no speech heard",)))
        return results


def _see_frame(driver: TurnDriver, path: str, now: float, speaking: bool = False) -> TurnResult:
    from teachbot.perception.vision.images import ImageError, load_image

    try:
        frame = load_image(path)
    except ImageError as exc:
        return TurnResult("interaction", now, errors=(str(exc),))
    return driver.frame(frame, now, path, speaking=speaking)


def _with_seed(config: TeachbotConfig, seed: int) -> TeachbotConfig:

    return replace(config, dialogue=replace(config.dialogue, seed=seed))


def _check_turn(
    scenario: Scenario,
    number: int,
    turn: Turn,
    results: Sequence[TurnResult],
    agent: Agent,
    out: ScenarioResult,
) -> None:
    replies = " ".join(r.text for res in results for r in res.replies)
    parse = next((r.parse for r in results if r.parse is not None), None)
    mode = next((r.mode for r in results if r.mode is not None), None)
    answer = next((r.answer for r in reversed(results) if r.answer is not None), None)
    errors = [e for r in results for e in r.errors]
    learned = [c.label for r in results for c in r.changes if c.op == "learn"]
    seen = next((r.interaction for r in results if r.interaction is not None), None)
    labels = set(agent.memory.labels())
    heard = [r.parse.text for r in results if r.parse is not None]
    record = {
        "turn": number,
        "say": turn.say if turn.say is not None else (" / ".join(heard) if heard else None),
        "heard": " / ".join(heard) if heard else None,
        "audio": turn.audio,
        "intent": str(parse.intent) if parse else None,
        "label": parse.label if parse else None,
        "mode": str(mode) if mode else None,
        "answer": answer,
        "reply": replies,
        "state": agent.state,
        "learned": learned,
        "errors": errors,
        "interaction": str(seen) if seen is not None else None,
        "results": [r.to_dict(agent.state) for r in results],  # each event's own wire form
    }
    out.turns.append(record)

    def fail(message: str) -> None:
        out.failures.append(f"{scenario.path}:{turn.line}: turn {number}: {message}")

    e = turn.expect
    if errors and "error" not in e:
        fail(f"input error: {errors[0]}")
    for key, got in (
        ("intent", record["intent"]),
        ("mode", record["mode"]),
        ("interaction", record["interaction"]),
    ):
        if key in e and e[key] != got:
            fail(f"expected {key} {e[key]}, got {got}")
    if "label" in e and e["label"] != record["label"]:
        fail(f"expected label {e['label']!r}, got {record['label']!r}")
    if "answer" in e and e["answer"] != answer:
        fail(f"expected answer {e['answer']!r}, got {answer!r} (reply: {replies!r})")
    if "state" in e and e["state"] != agent.state:
        fail(f"expected state {e['state']}, got {agent.state}")
    if "reply" in e and not e["reply"].search(replies):
        fail(f"reply {replies!r} does not match /{e['reply'].pattern}/")
    if e.get("no_reply") and replies:
        fail(f"expected no reply, got {replies!r}")
    if "error" in e and not any(e["error"].search(x) for x in errors):
        fail(f"expected an input error matching /{e['error'].pattern}/, got {errors}")
    for label in e.get("knows", []):
        if label not in labels:
            fail(f"expected the memory to know {label!r} (knows {sorted(labels)})")
    for label in e.get("not_knows", []):
        if label in labels:
            fail(f"expected the memory not to know {label!r}")
    if "learned" in e and sorted(set(learned)) != sorted(set(e["learned"])):
        fail(f"expected to learn {e['learned']}, learned {learned}")
