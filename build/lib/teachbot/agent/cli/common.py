"""What every command family shares: the error for bad usage, the parser class, JSON out."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, NoReturn

from teachbot.agent import paths
from teachbot.agent.config import TeachbotConfig
from teachbot.common import TeachbotError

__all__ = ["Parser", "UsageError", "memory_path", "open_store", "print_json", "shown"]


class UsageError(TeachbotError, ValueError):
    """Bad command-line input."""


class Parser(argparse.ArgumentParser):
    """argparse that reports a usage error as one line and exit status 2."""

    def error(self, message: str) -> NoReturn:
        raise UsageError(f"{self.prog}: {message}")


def print_json(obj: Any) -> None:
    sys.stdout.write(json.dumps(obj, ensure_ascii=False) + "\n")


def shown(path: Path | str) -> str:
    """A memory as printed: a server URL without its password (``memory.postgres.redact``)."""
    from teachbot.agent.paths import is_memory_url

    if not is_memory_url(path):
        return str(path)
    from teachbot.memory.pg_connection import redact

    return redact(str(path))


def memory_path(args: argparse.Namespace, config: TeachbotConfig) -> Path | str:
    """``--memory``, else the config's ``memory.path``, else the data folder's."""
    return paths.memory_path(getattr(args, "memory", None), config)


def open_store(path: Path | str, config: TeachbotConfig, write: bool) -> Any:
    """The memory at ``path``; a new file takes its learner and descriptor from the config."""
    from teachbot.agent.core import open_memory

    return open_memory(path, config, write, check_descriptor=False)
