"""``teachbot parse``, ``scenario`` and ``diagram``: the dialogue without a camera or microphone."""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path
from typing import Any

from teachbot.agent.cli.common import UsageError, print_json
from teachbot.agent.config import TeachbotConfig
from teachbot.common import TeachbotError


def _cmd_parse(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from teachbot.dialogue.understanding import UtteranceParser

    d = config.dialogue
    parser = UtteranceParser(d.language, d.grammar, d.lexicon, d.lexicon_path)
    parser.setup()
    texts = args.texts if args.texts != ["-"] else [line.rstrip("\n") for line in sys.stdin]
    for text in texts:
        print_json(parser.parse(text).as_dict())
    return 0


def _cmd_scenario(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from teachbot.agent.harness.scenario import load_scenario, run_scenario, scenario_files

    files = scenario_files(args.files)
    if not files:
        raise UsageError(f"no scenario files in {', '.join(args.files)}")
    scenarios = [load_scenario(f) for f in files]  # every file is checked before any runs
    if args.log_dir is not None and Path(args.log_dir).exists() and not Path(args.log_dir).is_dir():
        raise UsageError(f"--log-dir {args.log_dir}: not a folder")
    from teachbot.memory.store import is_database_file

    if args.json is not None and is_database_file(args.json):
        raise UsageError(f"--json {args.json}: that is a database file (a memory?)")
    base = config if args.config else None
    results = []
    for scenario in scenarios:
        result = run_scenario(scenario, config=base, log_dir=args.log_dir)
        results.append(result)
        if result.status == "skipped":
            print(f"SKIP {scenario.name} ({scenario.path}): {result.reason}")
        elif result.status == "passed":
            print(f"PASS {scenario.name} ({scenario.path})")
        else:
            print(f"FAIL {scenario.name} ({scenario.path})")
            for failure in result.failures:
                print(f"     {failure}")
    passed = sum(r.status == "passed" for r in results)
    failed = sum(r.status == "failed" for r in results)
    skipped = sum(r.status == "skipped" for r in results)
    print(f"{passed} passed, {failed} failed" + (f", {skipped} skipped" if skipped else ""))
    if args.json:
        report = {
            "passed": passed,
            "failed": failed,
            "skipped": skipped,
            "scenarios": [r.as_dict() for r in results],
        }
        Path(args.json).write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return 0 if failed == 0 else 1


def _cmd_diagram(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from teachbot.dialogue.conversation import mermaid_diagram

    text = mermaid_diagram()
    if args.out:
        _write_diagram(Path(args.out), f"```mermaid\n{text}\n```\n")
    else:
        print(text)
    return 0


_MERMAID_BLOCK = re.compile(r"```mermaid\n.*?\n```\n?", re.DOTALL)


def _write_diagram(path: Path, block: str) -> None:
    """A new file holds the diagram; in a page that has one, only that block is redrawn (the
    prose around it is the page's own)."""
    if path.is_dir():
        raise TeachbotError(f"{path}: is a folder, not a Markdown file")
    old = path.read_text(encoding="utf-8") if path.exists() else ""
    new, count = _MERMAID_BLOCK.subn(lambda _: block, old, count=1)
    path.write_text(new if count else block + old, encoding="utf-8")


def register(sub: Any) -> None:
    """Add this family's sub-commands."""
    pa = sub.add_parser("parse", help="what an utterance means: one JSON line per text")
    pa.add_argument("texts", nargs="+", help="utterances (- reads one per line from stdin)")
    pa.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    pa.set_defaults(handler=_cmd_parse)

    sc = sub.add_parser("scenario", help="run scripted scenario files (or folders of them)")
    sc.add_argument("files", nargs="+", help="scenario YAML files or folders of them")
    sc.add_argument("--json", help="write the per-turn report here")
    sc.add_argument("--log-dir", help="write each scenario's session log (JSON lines) here")
    sc.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    sc.set_defaults(handler=_cmd_scenario)

    dg = sub.add_parser("diagram", help="the dialogue state machine as a Mermaid diagram")
    dg.add_argument("--out", help="write a Markdown file with the diagram")
    dg.set_defaults(handler=_cmd_diagram)
