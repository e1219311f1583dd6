"""Every scenario in scenarios/ runs as a test; the loader rejects bad files with file:line."""

from __future__ import annotations

from pathlib import Path

import pytest

from teachbot.agent.harness.scenario import (
    ScenarioError,
    check_memory_log,
    load_scenario,
    run_scenario,
    scenario_files,
)
from tests.conftest import passes_scenario

SCENARIOS = scenario_files([Path(__file__).resolve().parents[1] / "scenarios"])


def test_there_are_enough_scenarios() -> None:
    assert len(SCENARIOS) >= 12
    assert len([p for p in SCENARIOS if p.parent.name == "messy"]) >= 30


def _log(*changes: dict[str, object]) -> list[dict[str, object]]:
    return [{"type": "utterance", "decisions": [{"action": "x", "changes": [c]}]} for c in changes]


def test_the_invariant_catches_a_view_learned_under_the_wrong_name() -> None:
    learn = {"op": "learn", "label": "pear", "views": ["/d/obj013/000.png", "/d/obj025/000.png"]}
    assert check_memory_log(_log(learn))  # two objects under one label
    meant = {"/d/obj013/000.png": frozenset({"can"}), "/d/obj025/000.png": frozenset({"pear"})}
    problems = check_memory_log(_log(learn), meant.get)
    assert len(problems) == 1 and "obj013" in problems[0]
    ok = {"op": "learn", "label": "pear", "views": ["/d/obj025/000.png", "/d/obj025/010.png"]}
    assert check_memory_log(_log(ok)) == []


def test_the_invariant_follows_rollbacks_and_relabels() -> None:
    cup = {"op": "learn", "label": "cup", "views": ["/d/obj031/000.png"]}
    back = {"op": "rollback", "label": "cup"}
    bowl = {"op": "learn", "label": "cup", "views": ["/d/obj045/000.png"]}
    assert check_memory_log(_log(cup, back, bowl)) == []
    assert check_memory_log(_log(cup, bowl))
    rename = {"op": "relabel", "label": "mug", "old_label": "cup"}
    mug = {"op": "learn", "label": "mug", "views": ["/d/obj045/000.png"]}
    assert check_memory_log(_log(cup, rename, mug))


def test_a_folder_is_searched_recursively(tmp_path: Path) -> None:
    (tmp_path / "a" / "b").mkdir(parents=True)
    (tmp_path / "a" / "b" / "s.yaml").write_text("name: x\nturns:\n  - say: hi\n")
    assert [p.name for p in scenario_files([tmp_path])] == ["s.yaml"]


@pytest.mark.parametrize("path", SCENARIOS, ids=[f"{p.parent.name}/{p.stem}" for p in SCENARIOS])
def test_scenario(path: Path) -> None:
    passes_scenario(path)


@pytest.mark.parametrize(
    ("text", "error"),
    [
        ("name: x\nturns:\n  - say: hi\n    colour: red\n", r"s.yaml:4: unknown turn key 'colour'"),
        ("name: x\nturns:\n  - say: hi\n    interaction: wave\n", r"s.yaml:4: interaction 'wave'"),
        ("name: x\nturns:\n  - say: hi\n    expect: {answr: x}\n", r"s.yaml:4: unknown expect key"),
        ("name: x\nturns:\n  - say: hi\n    expect: {intent: teaching}\n", r"intent 'teaching'"),
        ("name: x\nturns:\n  - say: hi\n    expect: {reply: '('}\n", r"bad regular expression"),
        ("name: x\nturns:\n  - say: hi\n    audio: a.wav\n", r"s.yaml:4: give say or audio"),
        ("name: x\nturns:\n  - frame: f.png\n    interaction: point\n", r"s.yaml:4: with a frame"),
        ("name: x\nturns:\n  - expect: {intent: teach}\n", r"turn 1 does nothing"),
        ("name: x\nturns: []\n", r"turns must be a non-empty list"),
        ("turns:\n  - say: hi\n", r"needs 'name'"),
        ("name: x\nturnz: []\n", r"s.yaml:2: unknown scenario key 'turnz'"),
        ("name: x\nturns:\n  - say: [hi\n", r"s.yaml:\d+: not valid YAML"),
        ("name: x\nturns:\n  - say: hi\n    view: a.png\n    candidates: [b.png]\n", "one of"),
    ],
)
def test_bad_scenario_files(tmp_path: Path, text: str, error: str) -> None:
    path = tmp_path / "s.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ScenarioError, match=error):
        load_scenario(path)


def test_a_failing_expectation_is_reported_with_its_line(tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    path.write_text("name: x\nturns:\n  - say: hello\n    expect: {intent: teach}\n", "utf-8")
    result = run_scenario(load_scenario(path))
    assert result.status == "failed"
    assert result.failures == [f"{path}:3: turn 1: expected intent teach, got other"]


def test_missing_requirement_skips(tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    path.write_text("name: x\nrequires: [nowhere]\nturns:\n  - say: hi\n", "utf-8")
    result = run_scenario(load_scenario(path))
    assert result.status == "skipped" and "nowhere" in (result.reason or "")


def test_named_memory_is_copied_not_changed(tmp_path: Path) -> None:
    from teachbot.memory.store import MemoryStore

    views = Path(__file__).resolve().parents[1] / "scenarios" / "views"
    start = tmp_path / "start.sqlite"
    path = tmp_path / "s.yaml"
    path.write_text(
        f"name: x\nturns:\n  - say: this is an apple\n    view: {views}/apple_1.png\n", "utf-8"
    )
    run_scenario(load_scenario(path))  # empty memory: fine
    with MemoryStore.open(start, descriptor="hcrgb"):
        pass
    path.write_text(
        f"name: x\nmemory: {start}\nturns:\n  - say: this is an apple\n"
        f"    view: {views}/apple_1.png\n    expect: {{knows: [apple]}}\n",
        "utf-8",
    )
    assert run_scenario(load_scenario(path)).status == "passed"
    with MemoryStore.open(start, read_only=True) as store:
        assert store.labels() == []


def test_audio_turns_go_through_the_recogniser(tmp_path: Path) -> None:
    import shutil
    import subprocess

    if not shutil.which("flite"):
        pytest.skip("needs flite (apt install flite)")
    for name, text in (("teach", "this is an apple"), ("ask", "what is this")):
        subprocess.run(
            ["flite", "-voice", "rms", "-t", text, "-o", str(tmp_path / f"{name}.wav")], check=True
        )
    views = Path(__file__).resolve().parents[1] / "scenarios" / "views"
    (tmp_path / "s.yaml").write_text(
        "name: spoken\nturns:\n"
        f"  - audio: teach.wav\n    view: {views / 'apple_1.png'}\n"
        "    expect: {intent: teach}\n"
        # the robot may ask back a recognised name ("Did I hear that right?"): yes; a "yes"
        # with nothing asked changes nothing
        "  - say: 'yes'\n    expect: {knows: [apple]}\n"
        f"  - audio: ask.wav\n    view: {views / 'apple_2.png'}\n"
        "    expect: {intent: query, answer: apple}\n"
        "  - audio: missing.wav\n    expect: {error: no such audio file}\n"
    )
    result = run_scenario(load_scenario(tmp_path / "s.yaml"))
    assert result.status == "passed", result.failures
    heard = result.turns[2]["heard"]  # the report says what the recogniser heard
    assert result.turns[2]["say"] == heard and "what" in heard.lower()
    assert result.turns[2]["audio"].endswith("ask.wav")
