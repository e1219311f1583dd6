"""``teachbot chat``: a typed conversation with the robot, for people (no camera, no microphone).

Each stdin line is what the person says. A line ``/show PATH`` or ``/point PATH`` (an object
view the gesture selects) or ``/frame PATH`` (a whole camera frame, through perception) comes
before the words it goes with; an empty line after it means "nothing said". Every reply is
printed as one line ``robot: ...``; the end of input ends the session; the memory is the
persistent one (``--memory`` or the config's).

Time is the conversation's own: each line is two seconds after the previous one, so the
robot's patience (asking "Show me the kettle." again, giving up) counts lines, not how fast
someone types.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any, TextIO

from teachbot.agent.cli.common import memory_path
from teachbot.agent.config import TeachbotConfig

__all__ = ["register", "run_chat"]

#: Seconds of conversation time between two typed lines.
LINE_GAP = 2.0

_GESTURES = {"/show": "show", "/point": "point", "/frame": "frame"}


def _lines(stream: TextIO) -> Iterator[str]:
    for line in stream:
        yield line.rstrip("\r\n")


def run_chat(agent: Any, stream: TextIO, out: TextIO, err: TextIO) -> int:
    """Feed typed lines to a set-up agent; returns the number of lines read."""
    from teachbot.perception.events import Interaction, InteractionKind, ObjectView, Utterance
    from teachbot.perception.vision.images import ImageError, load_image

    def say(results: list[Any]) -> None:
        for result in results:
            if result is None:
                continue
            for error in result.errors:
                err.write(f"teachbot: {error}\n")
            for reply in result.replies:
                out.write(f"robot: {reply.text}\n")
        out.flush()

    lines = _lines(stream)
    now = 0.0
    count = 0
    pending = next(lines, None)
    while pending is not None:
        line, pending = pending, next(lines, None)
        count += 1
        now += LINE_GAP
        text = line.strip()
        command, _, arg = text.partition(" ")
        if command in _GESTURES:
            path = arg.strip()
            if not path:
                err.write(f"teachbot: {command} needs a file (e.g. {command} mug.png)\n")
                continue
            if not Path(path).is_file():
                err.write(f"teachbot: {path}: no such file\n")
                continue
            words_follow = pending is not None and not pending.strip().startswith("/")
            words_follow = words_follow and bool(pending and pending.strip())
            if command == "/frame":
                try:
                    frame = load_image(path)
                except ImageError as exc:
                    err.write(f"teachbot: {exc}\n")
                    continue
                results = [agent.see_frame(frame, now, path, speaking=words_follow)]
            else:
                kind = InteractionKind(_GESTURES[command])
                event = Interaction(kind, now, (ObjectView(str(Path(path).resolve())),))
                results = [agent.see(event, speaking=words_follow)]
            if not words_follow:
                results.append(agent.settle(now))
            say(results)
            if words_follow:
                now -= LINE_GAP - 0.1  # the words come right after the gesture
            continue
        if text.startswith("/"):
            err.write(f"teachbot: unknown command {command!r} (use /show, /point or /frame)\n")
            continue
        if not text:
            say([agent.tick(now)])
            continue
        duration = 0.3 * max(1, len(text.split()))
        say([agent.hear(Utterance(text, now, now + duration))])
        now += duration
    say([agent.settle(now)])
    return count


def _cmd_chat(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from teachbot.agent.core import Agent

    memory = memory_path(args, config)
    if isinstance(memory, Path):
        memory.parent.mkdir(parents=True, exist_ok=True)
    with Agent(config, memory_path=memory, log_path=args.log) as agent:
        run_chat(agent, sys.stdin, sys.stdout, sys.stderr)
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
