"""``teachbot memory list|show|forget|relabel|export|import|learn|recognize``: the persistent
object memory."""

from __future__ import annotations

import argparse
import logging
import sqlite3
from pathlib import Path
from typing import Any

import numpy as np

from teachbot.agent.cli.common import (
    Parser,
    UsageError,
    memory_path,
    open_store,
    print_json,
    shown,
)
from teachbot.agent.config import TeachbotConfig
from teachbot.agent.paths import descriptor_cache_path
from teachbot.agent.views import ViewDescriber
from teachbot.common import TeachbotError

log = logging.getLogger(__name__)


def _parse_box(text: str | None) -> tuple[int, int, int, int] | None:
    if text is None:
        return None
    try:
        x, y, w, h = (int(v) for v in text.split(","))
    except ValueError:
        raise UsageError(f"--box must be x,y,w,h in pixels, got {text!r}") from None
    return x, y, w, h


def _summarise_state(state: dict[str, np.ndarray]) -> dict[str, Any]:
    summary: dict[str, Any] = {}
    for key, value in state.items():
        if value.ndim == 0:
            summary[key] = value.item()
        elif value.ndim == 1 and value.size <= 64 and value.dtype.kind in "iu":
            summary[key] = value.tolist()
        else:
            summary[key] = {"shape": list(value.shape)}
    return summary


def _cmd_memory(args: argparse.Namespace, config: TeachbotConfig) -> int:
    """Everything that can be checked is checked read-only first: a bad command never
    creates or changes the memory file."""
    from teachbot.memory.base import LabelError, check_label

    action = args.action
    if action == "copy":
        return _copy(args, config)
    path = memory_path(args, config)
    named = getattr(args, "memory", None) is not None
    reads = action in ("list", "show", "export", "recognize", "forget", "relabel")
    if reads and named and isinstance(path, Path) and not path.is_file():
        # a mistyped --memory was read as an empty memory ("labels": 0, exit 0)
        raise UsageError(f"{path}: no such memory file (memory learn or import creates one)")
    if action == "forget" and len(set(args.labels)) != len(args.labels):
        raise UsageError("memory forget: a label is given twice")
    with open_store(path, config, write=False) as current:
        known = set(current.labels())
        descriptor_name = current.descriptor or config.descriptor.name
        if action in ("forget", "relabel"):
            wanted = args.labels if action == "forget" else [args.old]
            for name in [check_label(name) for name in wanted]:
                if name not in known:
                    listing = ", ".join(sorted(known)[:10]) or "nothing yet"
                    raise LabelError(f"unknown label {name!r} (known: {listing})")
            if action == "relabel" and check_label(args.new) == check_label(args.old):
                raise UsageError(f"{args.old!r} is already called that; nothing to rename")
        label: str | None = None
        vectors: np.ndarray | None = None
        if action in ("learn", "recognize"):
            label = check_label(args.label) if action == "learn" else None
            describer = _describer(descriptor_name, config)
            with describer:
                vectors = describer.describe_files(args.images, _parse_box(args.box), args.mask)
        if action == "import":  # every check import_ makes, so a bad file creates nothing
            current.check_import(args.file, replace=args.replace)
        if (
            action == "export"
            and isinstance(path, Path)
            and Path(args.file).resolve() == path.resolve()
        ):
            raise UsageError(f"{args.file}: that is the memory itself; export to another file")
        from teachbot.memory.store import is_database_file

        if action == "export" and is_database_file(args.file):
            raise UsageError(f"{args.file}: that is a database file (a memory?); export elsewhere")
        if action in ("list", "show", "export", "recognize"):
            _memory_read(args, current, vectors)
            return 0
    with open_store(path, config, write=True) as store:
        if action == "forget":
            for label in args.labels:
                print_json({"forgot": label, "seq": store.forget(label)})
        elif action == "relabel":
            seq = store.relabel(args.old, args.new)
            print_json({"relabelled": args.old, "as": args.new, "seq": seq})
        elif action == "import":
            labels = store.import_(args.file, replace=args.replace)
            print_json({"imported": str(args.file), "labels": labels, "replace": args.replace})
        elif action == "learn" and label is not None and vectors is not None:
            for image, vector in zip(args.images, vectors, strict=True):
                seq = store.learn_one(vector, label)
                print_json(
                    {
                        "image": image,
                        "label": label,
                        "seq": seq,
                        "vectors": store.stats().per_label[label],
                    }
                )
    return 0


def _describer(descriptor_name: str, config: TeachbotConfig) -> ViewDescriber:
    """The describer, cached unless the config says not (a cache that cannot be opened, as in a
    read-only home, is left out by the describer itself)."""
    return ViewDescriber(
        descriptor_name, descriptor_cache_path() if config.descriptor.cache else None
    )


def _copy(args: argparse.Namespace, config: TeachbotConfig) -> int:
    """``memory copy SRC DST``: a file or server memory into a new (empty) one."""
    from teachbot.agent.paths import memory_path as resolve

    source_path, target_path = resolve(args.source, config), resolve(args.target, config)
    if str(source_path) == str(target_path):
        raise UsageError("memory copy: the source and the target are the same memory")
    if isinstance(source_path, Path) and not source_path.is_file():
        raise UsageError(f"memory copy: {source_path}: no such memory file")
    with open_store(source_path, config, write=False) as source:
        with open_store(target_path, config, write=False) as target:
            if target.labels():
                raise UsageError(
                    f"memory copy: {shown(target_path)} already holds objects; "
                    "copy into a new memory"
                )
        with open_store(target_path, config, write=True) as target:
            count = source.copy_into(target)
            vectors = target.stats().stored_vectors
            labels = target.labels()
    from teachbot.agent.service.thumbnails import copy_thumbnails
    from teachbot.memory.pg_connection import redact

    out: dict[str, Any] = {
        "copied": shown(source_path),
        "to": shown(target_path),
        "labels": count,
        "stored_vectors": vectors,
    }
    try:  # the objects are copied: pictures that do not make it are said, not undone
        out["thumbnails"] = copy_thumbnails(source_path, target_path, labels)
    except (TeachbotError, OSError, sqlite3.Error) as exc:
        out["thumbnails"] = 0
        out["warning"] = f"the thumbnails were not copied ({redact(str(exc))})"
    print_json(out)
    return 0


def _memory_read(args: argparse.Namespace, store: Any, vectors: np.ndarray | None) -> None:
    from teachbot.memory.base import LabelError, check_label

    action = args.action
    if action == "list":
        for label, size in store.stats().per_label.items():
            print_json({"label": label, "vectors": size})
    elif action == "show" and args.label is None:
        stats = store.stats()
        print_json(
            {
                "path": shown(store.path),
                "learner": store.learner_name,
                "params": store.learner.params(),
                "descriptor": store.descriptor,
                "dim": store.dim,
                "labels": stats.n_labels,
                "stored_vectors": stats.stored_vectors,
                "updates": stats.n_updates,
                "integrity": store.integrity_check(),
            }
        )
    elif action == "show":
        label = check_label(args.label)
        if label not in store.labels():
            raise LabelError(f"unknown label {label!r}")
        print_json(
            {
                "label": label,
                "vectors": store.stats().per_label[label],
                "state": _summarise_state(store.learner.label_state(label)),
                "events": [
                    {"seq": e.seq, "time": e.time, "op": e.op, **e.detail}
                    for e in store.events(label=label, limit=20)
                ],
            }
        )
    elif action == "export":
        store.export(args.file)
        print_json({"exported": str(args.file), "labels": len(store.labels())})
    elif action == "recognize" and vectors is not None:
        for image, vector in zip(args.images, vectors, strict=True):
            rec = store.recognize(vector)
            print_json(
                {
                    "image": image,
                    "label": None if rec.unknown else rec.label,
                    "best": rec.label,
                    "confidence": round(rec.confidence, 4),
                    "distance": None if not np.isfinite(rec.distance) else round(rec.distance, 6),
                    "unknown": rec.unknown,
                    "threshold": rec.threshold,
                }
            )


def register(sub: Any) -> None:
    """Add this family's sub-commands."""
    mem = sub.add_parser("memory", help="the persistent object memory")
    memory_help = "the memory file or postgresql://USER@HOST:PORT/DB (default: config)"
    mem.add_argument("--memory", help=memory_help)
    mem.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    mem_sub = mem.add_subparsers(dest="action", required=True, parser_class=Parser)
    mem_sub.add_parser("list", help="one JSON line per known object")
    show = mem_sub.add_parser("show", help="the memory, or one object in detail")
    show.add_argument("label", nargs="?", help="one object (default: the whole memory)")
    forget = mem_sub.add_parser("forget", help="forget objects")
    forget.add_argument("labels", nargs="+", help="the objects' names")
    relabel = mem_sub.add_parser("relabel", help="rename an object (joins a known one)")
    relabel.add_argument("old", help="the name it has")
    relabel.add_argument("new", help="the name it gets")
    export = mem_sub.add_parser("export", help="write a portable file")
    export.add_argument("file", help="the portable file to write (.npz)")
    imp = mem_sub.add_parser("import", help="add the objects of a portable file")
    imp.add_argument("file", help="a file written by memory export")
    imp.add_argument("--replace", action="store_true", help="empty this memory first")
    copy = mem_sub.add_parser(
        "copy", help="copy a memory (file or postgresql:// URL) into a new one"
    )
    copy.add_argument("source", help="the memory to copy: a file or a postgresql:// URL")
    copy.add_argument("target", help="a new (empty) memory: a file or a postgresql:// URL")
    for name, text in (
        ("learn", "learn views of one object"),
        ("recognize", "what is this? for each image"),
    ):
        p = mem_sub.add_parser(name, help=text)
        p.add_argument("images", nargs="+", help="image files, one view each")
        if name == "learn":
            p.add_argument("--label", required=True, help="the object's name")
        p.add_argument("--box", help="crop x,y,w,h before describing")
        p.add_argument("--mask", help="object mask image")
    # "teachbot memory list --memory m.db" as well as "teachbot memory --memory m.db list":
    # people put the option after the action too. SUPPRESS keeps the parent's value when absent.
    for action in mem_sub.choices.values():
        action.add_argument("--memory", default=argparse.SUPPRESS, help=memory_help)
        action.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    mem.set_defaults(handler=_cmd_memory)
