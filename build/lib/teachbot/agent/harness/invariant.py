"""The session-log invariant: every memory change names exactly the views the person meant.

The scenario runner checks it on every run (``teachbot scenario``); it reads a session log, so
it can check any recorded session too.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

__all__ = ["check_memory_log", "fold_changes", "memory_content", "view_identity"]

_OBJ_DIR = re.compile(r"obj\d+$")
_NUMBERED = re.compile(r"^(.*?)[_-]?\d+$")


def view_identity(source: str) -> str | None:
    """Which physical object a view file shows, from its path; None when the path says not
    (whole camera frames: the target is wherever the gesture went)."""
    path = Path(source.split("@", 1)[0])
    parent = path.parent.name
    if _OBJ_DIR.match(parent):
        return f"{path.parent.parent.name}/{parent}"
    if parent in ("views", "patches"):
        match = _NUMBERED.match(path.stem)
        return match.group(1) if match and match.group(1) else path.stem
    if parent in ("frames", "") or "@" in source:
        return None
    return f"{path.parent.parent.name}/{parent}"


def check_memory_log(
    records: Sequence[Mapping[str, Any]],
    meant: Callable[[str], frozenset[str] | None] | None = None,
) -> list[str]:
    """Problems with the memory changes of a session log: a view learned under a name the
    person did not mean for it (``meant(view)`` gives the names they meant; an empty set:
    none), or, without ``meant``, one label holding views of two different objects."""
    problems: list[str] = []

    def check(held: Mapping[str, list[list[str]]], label: str, where: str) -> None:
        views = [v for group in held.get(label, []) for v in group]
        if meant is not None:
            for view in views:
                names = meant(view)
                if names is not None and label not in names:
                    problems.append(f"{where}: {view} learned as {label!r}, meant {sorted(names)}")
            return
        kinds = {k for k in (view_identity(v) for v in views) if k is not None}
        if len(kinds) > 1:
            problems.append(f"{where}: {label!r} holds views of {sorted(kinds)}")

    fold_changes(records, check)
    # a problem found once per change is enough
    return list(dict.fromkeys(problems))


def fold_changes(
    records: Sequence[Mapping[str, Any]],
    changed: Callable[[Mapping[str, list[list[str]]], str, str], None] | None = None,
) -> dict[str, list[list[str]]]:
    """The memory a session log leaves: label -> its learn groups (the views of each learn),
    folded from every decision's changes in order. ``changed(held, label, where)`` is called
    after each change that adds views to a label."""
    held: dict[str, list[list[str]]] = {}
    for number, record in enumerate(records, 1):
        for decision in record.get("decisions", []):
            for change in decision.get("changes", []):
                op, label = change.get("op"), change.get("label")
                where = f"log record {number} ({decision.get('action')})"
                if op == "learn":
                    held.setdefault(label, []).append(list(change.get("views", [])))
                elif op == "forget":
                    held.pop(label, None)
                    continue
                elif op == "rollback":
                    if held.get(label):
                        held[label].pop()
                    if not held.get(label):
                        held.pop(label, None)
                    continue
                elif op == "relabel":
                    old = change.get("old_label")
                    held.setdefault(label, []).extend(held.pop(old, []))
                else:
                    continue
                if changed is not None:
                    changed(held, label, where)
    return held


def memory_content(records: Sequence[Mapping[str, Any]]) -> dict[str, list[str]]:
    """label -> the file names of the views a session log left it with, sorted."""
    return {
        label: sorted(Path(v.split("@", 1)[0]).name for group in groups for v in group)
        for label, groups in fold_changes(records).items()
    }


def _meant(objects: tuple[tuple[str, str], ...]) -> Callable[[str], frozenset[str] | None]:
    def meant(source: str) -> frozenset[str] | None:
        path = source.split("@", 1)[0]
        names = frozenset(
            label
            for label, prefix in objects
            if prefix and (path == prefix or path.startswith(prefix.rstrip("/") + "/"))
        )
        return names

    return meant
