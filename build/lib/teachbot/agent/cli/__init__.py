"""The ``teachbot`` command line (also ``python -m teachbot``).

Exit status: 0 on success, 2 on bad input with one line on stderr (never a traceback),
130 when interrupted. Commands print JSON (one object per line) where docs/interfaces.md says so.
"""

from __future__ import annotations

import argparse
import errno
import io
import logging
import os
import sqlite3
import sys
from collections.abc import Sequence

from teachbot.agent.cli import (
    chat,
    dialogue,
    evaluation,
    memory,
    perception,
    service,
    sessions,
    speech,
)
from teachbot.agent.cli.common import Parser, UsageError
from teachbot.agent.config import load_config
from teachbot.common import LOGGER_ROOT, TeachbotError, __version__

__all__ = ["build_parser", "main", "run"]


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog="teachbot",
        description="Teach a robot new objects by pointing, showing and speaking.",
    )
    parser.add_argument("--config", help="YAML configuration file")
    parser.add_argument(
        "--verbose", "-v", action="store_true", help="log what teachbot and its engines do"
    )
    parser.add_argument("--version", action="version", version=f"teachbot {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    for family in (evaluation, dialogue, chat, perception, speech, memory, sessions, service):
        family.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run one command. Bad input (a :class:`TeachbotError`, an OS error on the user's own
    path) is exit 2 with one line on stderr; anything else is a bug and keeps its traceback."""
    if sys.stdout is None:  # started with stdout closed (``>&-``): refuse before any change
        return _fail("standard output is closed; nothing was done")
    if sys.stdin is None:  # ``<&-``: only a command that reads it fails, and it fails clean
        sys.stdin = _ClosedInput()
    argv = list(sys.argv[1:] if argv is None else argv)
    for number, arg in enumerate(argv, 1):
        if not _encodable(arg):
            return _fail(f"argument {number} is not valid UTF-8 ({arg!r})")
    try:
        args = build_parser().parse_args(argv)
        _configure_logging(args.verbose)
        config = load_config(args.config)
        return int(args.handler(args, config))
    except KeyboardInterrupt:
        sys.stderr.write("teachbot: interrupted\n")
        return 130
    except BrokenPipeError:
        return _closed_pipe()
    except TeachbotError as exc:
        return _fail(str(exc))
    except OSError as exc:
        if exc.errno == errno.EPIPE:
            return _closed_pipe()
        if exc.filename is None and exc.errno is None:
            raise
        where = f"{exc.filename}: " if exc.filename is not None else ""
        return _fail(f"{where}{exc.strerror or exc}")
    except sqlite3.Error as exc:
        return _fail(f"memory database: {exc}")


def run() -> None:
    """The ``teachbot`` executable: :func:`main`, with the engines' native chatter filtered
    unless ``--verbose``."""
    argv = sys.argv[1:]
    if not {"-v", "--verbose"} & set(argv):
        from teachbot.agent.cli.quiet import filter_native_stderr

        filter_native_stderr()
    sys.exit(main(argv))


#: The loggers of teachbot's own rooms (``teachbot.native``: the engines' native lines).
_OWN_LOGGERS = (LOGGER_ROOT,)


def _configure_logging(verbose: bool) -> None:
    """teachbot's warnings as ``teachbot: note: ...`` lines; with ``--verbose`` its debug log
    too, and the engines' native lines that :mod:`teachbot.agent.cli.quiet` otherwise keeps off."""
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(
        logging.Formatter("%(asctime)s %(name)s %(levelname)s: %(message)s")
        if verbose
        else logging.Formatter("teachbot: note: %(message)s")
    )
    for name in _OWN_LOGGERS:
        own = logging.getLogger(name)
        own.handlers = [h for h in own.handlers if isinstance(h, logging.NullHandler)]
        own.addHandler(handler)
        own.setLevel(logging.DEBUG if verbose else logging.WARNING)
        own.propagate = False


def _encodable(text: str) -> bool:
    """False for text holding lone surrogates (bytes that were not UTF-8 in ``argv``): no
    label, path or utterance may carry them into the memory or the output."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return False
    return True


class _ClosedInput(io.TextIOBase):
    """Standard input when the process started without one: reading it is a usage error."""

    def read(self, size: int | None = -1) -> str:
        raise UsageError("standard input is closed; nothing to read")

    def readline(self, size: int | None = -1) -> str:  # type: ignore[override]
        raise UsageError("standard input is closed; nothing to read")

    def readable(self) -> bool:
        return True


def _closed_pipe() -> int:
    """The reader went away (``teachbot parse - | head -1``): end quietly, as cat does."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except OSError:
        pass
    return 0


def _fail(message: str) -> int:
    from teachbot.memory.pg_connection import redact  # a server URL's password never reaches stderr

    line = redact(" ".join(message.split())) or "error"
    prefix = "teachbot: "
    while line.startswith(prefix):
        line = line[len(prefix) :]
    if sys.stderr is not None:  # ``2>&-``: the exit status still says it
        sys.stderr.write(f"teachbot: error: {line}\n")
    return 2
