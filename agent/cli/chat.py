"""``teachbot chat``: a typed conversation with the robot, for people (no camera, no microphone).

Each line is what the person says. A line ``/show PATH`` or ``/point PATH`` (an object view the
gesture selects) or ``/frame PATH`` (a whole camera frame, through perception) is a gesture;
the words that follow it claim it by the dialogue's one rule (docs/dialogue.md). Every reply is
printed as one line ``robot: ...``; the end of input ends the session; the memory is the
persistent one (``--memory`` or the config's); ``/quit`` or ``/exit`` ends it too.

In a terminal, time is the wall clock: a prompt, a greeting, readline history, and each reply
printed the moment the robot decides it (a timer lets the robot's patience run while nobody
types: "Show me the kettle." comes by itself). From a pipe, time is the script's: each line two
seconds after the last, an empty line a pause long enough that nothing said later claims the
gesture before it, ``/wait SECONDS`` lets time pass and ``/at SECONDS`` sets it, so a script
gives the same conversation on every machine.
"""

from __future__ import annotations

import argparse
import contextlib
import queue
import sys
import threading
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, TextIO

from teachbot.agent.cli.common import memory_path
from teachbot.agent.config import TeachbotConfig

if TYPE_CHECKING:
    from teachbot.agent.core import TurnResult
    from teachbot.agent.session.driver import TurnDriver

__all__ = ["register", "run_chat", "run_terminal"]

#: Seconds of conversation time between two lines of a script.
LINE_GAP = 2.0
PROMPT = "you> "
GREETING = "robot: Hello! Hold something up with /show PATH and tell me what it is (/quit ends)."
#: How often the terminal's timer lets the robot's time run (seconds).
TICK = 0.25

_GESTURES = {"/show": "show", "/point": "point", "/frame": "frame"}
_TIMES = ("/wait", "/at")
#: Lines that end the session, like the end of input.
_QUIT = ("/quit", "/exit")


class _Line:
    """One line, acted on through the driver; its results go to ``say``."""

    def __init__(self, driver: TurnDriver, err: TextIO, scripted: bool) -> None:
        self.driver = driver
        self.err = err
        self.scripted = scripted
        self._gap = False  # the next line of a script comes LINE_GAP later (unless timed)

    def __call__(self, line: str) -> list[TurnResult | None]:
        from teachbot.perception.events import InteractionKind, ObjectView
        from teachbot.perception.vision.images import ImageError, load_image

        driver = self.driver
        text = line.strip()
        command, _, arg = text.partition(" ")
        if self._gap and command not in _TIMES:
            driver.advance(LINE_GAP)
        self._gap = False
        if command in _GESTURES or command in _TIMES:
            arg = arg.strip()
            if not arg:
                example = "3" if command in _TIMES else "mug.png"
                self.err.write(f"teachbot: {command} needs a value (e.g. {command} {example})\n")
                return []
        if command in _TIMES:
            return [self._time(command, arg)]
        if command in _GESTURES:
            if not Path(arg).is_file():
                what = "a folder, not an image file" if Path(arg).is_dir() else "no such file"
                self.err.write(f"teachbot: {arg}: {what}\n")
                return []
            if command == "/frame":
                try:
                    frame = load_image(arg)
                except ImageError as exc:
                    self.err.write(f"teachbot: {exc}\n")
                    return []
                results: list[TurnResult | None] = [driver.frame(frame, source=arg)]
            else:
                kind = InteractionKind(_GESTURES[command])
                results = [driver.show(kind, (ObjectView(str(Path(arg).resolve())),))]
            self._next()
            return results
        if text.startswith("/"):
            self.err.write(
                f"teachbot: unknown command {command!r} "
                "(use /show, /point, /frame PATH, /wait or /at SECONDS, /quit)\n"
            )
            return []
        if not text:
            return [driver.pause()]  # "nothing said": the gesture before is settled
        result = driver.hear(driver.utterance(text, start=driver.now()))
        self._next()
        return [result]

    def _time(self, command: str, arg: str) -> TurnResult | None:
        driver = self.driver
        try:
            seconds = float(arg)
        except ValueError:
            self.err.write(f"teachbot: {command} needs seconds, got {arg!r}\n")
            return None
        if not self.scripted:
            self.err.write(f"teachbot: {command} is for scripts; here time is the clock's\n")
            return None
        if not 0 <= seconds < 1e9:
            self.err.write(f"teachbot: {command} needs 0 or more seconds, got {arg!r}\n")
            return None
        target = driver.now() + seconds if command == "/wait" else max(driver.now(), seconds)
        return driver.tick(target)

    def _next(self) -> None:
        self._gap = self.scripted


def _guarded(act: _Line, line: str, err: TextIO) -> list[TurnResult | None]:
    """One line; a bad one (an input error of teachbot's) is one line on stderr, and the
    conversation goes on."""
    from teachbot.common import TeachbotError

    try:
        return act(line)
    except TeachbotError as exc:
        err.write(f"teachbot: {' '.join(str(exc).split())}\n")
        return []


def _printer(out: TextIO, err: TextIO) -> Callable[[list[TurnResult | None]], None]:
    def say(results: list[TurnResult | None]) -> None:
        for result in results:
            if result is None:
                continue
            for error in result.errors:
                err.write(f"teachbot: {error}\n")
            for reply in result.replies:
                out.write(f"robot: {reply.text}\n")
        out.flush()

    return say


def run_chat(driver: TurnDriver, stream: TextIO, out: TextIO, err: TextIO) -> int:
    """A scripted chat (a pipe or a file) on the script's clock; returns the lines read."""
    say = _printer(out, err)
    act = _Line(driver, err, scripted=True)
    count = 0
    for raw in stream:
        if raw.strip().lower() in _QUIT:
            break
        count += 1
        say(_guarded(act, raw.rstrip("\r\n"), err))
    say([driver.pause()])
    return count


def run_terminal(driver: TurnDriver, out: TextIO, err: TextIO) -> int:
    """A person at a terminal: wall-clock time, a prompt, readline history, replies as soon as
    they are decided. Lines are read on a thread; the agent is only touched on this one."""
    with contextlib.suppress(ImportError):
        import readline  # noqa: F401 - input() gets line editing and history

    lines: queue.Queue[str | None] = queue.Queue()
    prompting = threading.Event()
    prompting.set()

    def read() -> None:
        while True:
            prompting.wait()
            prompting.clear()
            try:
                lines.put(input(PROMPT))
            except (EOFError, KeyboardInterrupt):
                lines.put(None)
                return

    say = _printer(out, err)

    def say_now(results: list[TurnResult | None]) -> None:
        """A reply while the person may be typing: above their line, which is redrawn."""
        if not any(r is not None and (r.replies or r.errors) for r in results):
            return
        out.write("\r\x1b[2K")
        say(results)
        buffer = ""
        with contextlib.suppress(ImportError):
            import readline

            buffer = readline.get_line_buffer()
        out.write(PROMPT + buffer)
        out.flush()

    act = _Line(driver, err, scripted=False)
    out.write(GREETING + "\n")
    out.flush()
    threading.Thread(target=read, name="teachbot-chat-input", daemon=True).start()
    count = 0
    while True:
        try:
            line = lines.get(timeout=TICK)
        except queue.Empty:
            say_now([driver.tick()])
            continue
        if line is None or line.strip().lower() in _QUIT:
            out.write("\n" if line is None else "")
            break
        count += 1
        say(_guarded(act, line, err))
        prompting.set()
    say([driver.pause()])
    return count


def _cmd_chat(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from teachbot.agent.core import Agent
    from teachbot.agent.session.driver import TurnDriver, wall_clock

    memory = memory_path(args, config)
    if isinstance(memory, Path):
        memory.parent.mkdir(parents=True, exist_ok=True)
    terminal = sys.stdin.isatty() and sys.stdout.isatty()
    with Agent(config, memory_path=memory, log_path=args.log) as agent:
        if terminal:
            run_terminal(TurnDriver(agent, wall_clock()), sys.stdout, sys.stderr)
        else:
            run_chat(TurnDriver(agent), sys.stdin, sys.stdout, sys.stderr)
    return 0


def register(sub: Any) -> None:
    """Add this family's sub-commands."""
    ch = sub.add_parser(
        "chat",
        help="talk to the robot by typing; /show, /point, /frame PATH for what you show",
        description="A typed conversation with the robot, for people (no camera, no microphone).",
    )
    ch.add_argument("--memory", help="the memory file (default: the config's)")
    ch.add_argument("--log", help="write the session log (JSON lines) to this file")
    ch.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    ch.set_defaults(handler=_cmd_chat)
