"""Front ends as people and robots meet them (issue 22): chat in a real terminal, a view posted
without words on the service's event stream, event times over HTTP, the one driver's clock."""

from __future__ import annotations

import json
import os
import pty
import select
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.test_service_helpers import needs_service, png, served

ROOT = Path(__file__).resolve().parents[1]
VIEWS = ROOT / "scenarios" / "views"


class Terminal:
    """``teachbot chat`` on a pseudo-terminal, as a person at a terminal runs it."""

    def __init__(self, memory: Path, env: dict[str, str]) -> None:
        self.master, slave = pty.openpty()
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "teachbot", "chat", "--memory", str(memory)],
            stdin=slave, stdout=slave, stderr=slave, cwd=ROOT, env=env, close_fds=True,
        )  # fmt: skip
        os.close(slave)
        self.screen = ""

    def wait_for(self, text: str, seconds: float) -> float:
        """Seconds until ``text`` appeared on the screen (fails after ``seconds``)."""
        start = time.monotonic()
        while text not in self.screen:
            left = start + seconds - time.monotonic()
            if left <= 0:
                raise AssertionError(
                    f"{text!r} not on the screen after {seconds} s:\n{self.screen}"
                )
            ready, _, _ = select.select([self.master], [], [], left)
            if ready:
                try:
                    self.screen += os.read(self.master, 4096).decode("utf-8", "replace")
                except OSError:  # the child closed the terminal
                    break
        if text not in self.screen:
            raise AssertionError(f"{text!r} never appeared:\n{self.screen}")
        return time.monotonic() - start

    def type(self, line: str) -> None:
        os.write(self.master, line.encode() + b"\r")

    def close(self) -> int:
        """Ctrl-D at an empty prompt ends the session. It is typed once the prompt is back, as
        a person does: readline reads the key in raw mode (typed ahead, while the terminal is
        still cooked, the line discipline keeps it as an end-of-file readline never sees)."""
        try:
            deadline = time.monotonic() + 10
            while not self.screen.endswith("you> ") and time.monotonic() < deadline:
                if select.select([self.master], [], [], 0.2)[0]:
                    self.screen += os.read(self.master, 4096).decode("utf-8", "replace")
            time.sleep(0.3)
            for _ in range(3):
                os.write(self.master, b"\x04")
                try:
                    return self.proc.wait(10)
                except subprocess.TimeoutExpired:
                    continue
            self.proc.kill()
            return self.proc.wait(10)
        finally:
            os.close(self.master)


def test_chat_in_a_terminal_prompts_greets_and_answers_without_the_next_line(
    tmp_path: Path,
) -> None:
    env = {**os.environ, "XDG_DATA_HOME": str(tmp_path), "TEACHBOT_CACHE_DIR": str(tmp_path)}
    term = Terminal(tmp_path / "m.sqlite", env)
    try:
        term.wait_for("robot: Hello!", 60)  # a one-line greeting
        term.wait_for("you> ", 10)  # a prompt
        term.type("this is a kettle")
        term.wait_for("Show", 10)  # the reply comes now, not when the next line is typed
        # nobody types: the robot's patience runs on the clock and it asks again by itself
        waited = term.wait_for("I still can't see the kettle", 15)
        assert waited > 2.0, "asked again before its view timeout"
        term.type(f"/show {VIEWS / 'mug_1.png'}")
        term.type("what do you know?")
        term.wait_for("I know one object: kettle.", 15)
    finally:
        code = term.close()
    assert code == 0


def test_a_view_without_words_is_on_the_event_stream(tmp_path: Path) -> None:
    needs_service()
    import httpx
    from websockets.sync.client import connect

    with (
        served(tmp_path) as server,
        httpx.Client(base_url=server.url) as client,
        connect(server.url.replace("http", "ws") + "/events", open_timeout=5) as ws,
    ):
        r = client.post(
            "/views?interaction=show",
            content=png((200, 30, 30)),
            headers={"content-type": "image/png"},
        )
        assert r.status_code == 200
        message = json.loads(ws.recv(timeout=10))
        assert message["type"] == "turn" and message["event"] == "interaction"
        assert message["interaction"] == "show" and message["changes"] == []


def test_event_times_pair_words_with_the_gesture_they_went_with(tmp_path: Path) -> None:
    """A robot stamps events with when they happened: a view stamped 20 s before the words is
    not theirs, however quickly it was posted; one stamped just before them is."""
    needs_service()
    import httpx

    with served(tmp_path) as server, httpx.Client(base_url=server.url) as client:
        now = client.get("/state").json()["now"]
        image = {"content": png((30, 200, 30)), "headers": {"content-type": "image/png"}}
        assert client.post("/views", params={"time": now}, **image).status_code == 200
        late = client.post("/utterances", json={"text": "this is a lime", "time": now + 20})
        assert late.json()["state"] == "awaiting_view" and late.json()["changes"] == []
        t = client.get("/state").json()["now"]  # the lime shown now; nothing said after it
        assert client.post("/views", params={"time": t}, **image).status_code == 200
        deadline = time.monotonic() + 15  # words starting within 3 s could still claim it
        while client.get("/objects").json() == [] and time.monotonic() < deadline:
            time.sleep(0.2)
        assert client.get("/objects").json() == [{"label": "lime", "views": 1}]
        for bad in ("soon", -1, 1e300, True):
            r = client.post("/utterances", json={"text": "hello", "time": bad})
            assert r.status_code == 400 and "time" in r.json()["error"]
        r = client.post("/views", params={"time": "nan"}, **image)
        assert r.status_code == 400


def test_the_driver_estimates_when_words_were_said_once() -> None:
    from teachbot.agent.core import Agent
    from teachbot.agent.session.driver import DriverError, TurnDriver, speech_seconds
    from teachbot.memory.learners import make_learner

    with Agent(memory=make_learner("incremental")) as agent:
        driver = TurnDriver(agent)
        u = driver.utterance("this is a red cup", end=10.0)
        assert (u.start, u.end) == (10.0 - speech_seconds("this is a red cup"), 10.0)
        u = driver.utterance("hello", start=12.0)
        assert u.end == pytest.approx(12.0 + speech_seconds("hello")) and driver.now() == u.end
        for bad in (float("nan"), -0.5, "x"):
            with pytest.raises(DriverError):
                driver.tick(bad)  # type: ignore[arg-type]
