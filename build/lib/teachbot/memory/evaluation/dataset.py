"""Manifest datasets: a folder with ``manifest.csv`` holding ``path,label,group`` and the
optional ``mask`` and ``box_x,box_y,box_w,box_h`` columns (see docs/interfaces.md)."""

from __future__ import annotations

import csv
import os
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

from teachbot.common import TeachbotError

__all__ = ["DatasetError", "ManifestDataset", "ManifestEntry", "load_manifest"]

_REQUIRED = ("path", "label", "group")
_BOX = ("box_x", "box_y", "box_w", "box_h")


class DatasetError(TeachbotError, ValueError):
    """The dataset folder or its manifest cannot be used; says which file and line."""


@dataclass(frozen=True)
class ManifestEntry:
    """One image of a manifest dataset."""

    path: Path
    """The image, absolute."""
    label: str
    """Object identity."""
    group: str
    """Cross-validation unit (user, session, viewpoint sector, condition)."""
    mask: Path | None = None
    """Foreground mask of the object, absolute, if the manifest has one."""
    box: tuple[int, int, int, int] | None = None
    """The object's box (x, y, w, h) in pixels, if the manifest has one."""
    line: int = 0
    """Line of the manifest this entry came from (for error messages)."""


@dataclass(frozen=True)
class ManifestDataset:
    """A dataset as its manifest describes it."""

    root: Path
    """The dataset folder."""
    entries: tuple[ManifestEntry, ...]
    """Every image, in manifest order."""

    @property
    def name(self) -> str:
        return self.root.name

    @property
    def groups(self) -> list[str]:
        return sorted({e.group for e in self.entries})

    @property
    def labels(self) -> list[str]:
        return sorted({e.label for e in self.entries})

    def summary(self) -> str:
        per_group = Counter(e.group for e in self.entries)
        return (
            f"{self.name}: {len(self.entries)} images, {len(self.labels)} labels, "
            f"{len(per_group)} groups"
        )


def load_manifest(folder: str | os.PathLike[str], check_files: bool = True) -> ManifestDataset:
    """Read ``folder/manifest.csv``; with ``check_files`` every image and mask must exist."""
    root = Path(folder).expanduser().resolve()
    manifest = root / "manifest.csv"
    if not root.is_dir():
        raise DatasetError(f"{root}: no such dataset folder")
    if not manifest.is_file():
        raise DatasetError(f"{root}: no manifest.csv in the dataset folder")
    try:
        with open(manifest, newline="", encoding="utf-8-sig") as handle:
            reader = csv.DictReader(handle)
            columns = reader.fieldnames or []
            missing = [c for c in _REQUIRED if c not in columns]
            if missing:
                raise DatasetError(f"{manifest}: missing column(s) {', '.join(missing)}")
            has_box = all(c in columns for c in _BOX)
            entries = [
                _entry(root, manifest, row, line, has_box)
                for line, row in enumerate(reader, start=2)
            ]
    except UnicodeDecodeError as exc:
        raise DatasetError(f"{manifest}: not UTF-8 text ({exc.reason})") from None
    except csv.Error as exc:
        raise DatasetError(f"{manifest}: not a CSV file ({exc})") from None
    if not entries:
        raise DatasetError(f"{manifest}: no rows")
    if check_files:
        absent = [e for e in entries if not e.path.is_file()]
        absent += [e for e in entries if e.mask is not None and not e.mask.is_file()]
        if absent:
            first = absent[0]
            raise DatasetError(
                f"{manifest}:{first.line}: {len(absent)} listed file(s) missing, "
                f"first {first.path if not first.path.is_file() else first.mask}"
            )
    return ManifestDataset(root, tuple(entries))


def _entry(
    root: Path, manifest: Path, row: dict[str, str], line: int, has_box: bool
) -> ManifestEntry:
    # whitespace folded as the memory folds labels, so scoring compares like with like
    path, label, group = (" ".join((row.get(c) or "").split()) for c in _REQUIRED)
    if not path or not label or not group:
        raise DatasetError(f"{manifest}:{line}: empty path, label or group")
    mask_text = (row.get("mask") or "").strip()
    box: tuple[int, int, int, int] | None = None
    if has_box and all((row.get(c) or "").strip() for c in _BOX):
        try:
            x, y, w, h = (int(float(row[c])) for c in _BOX)
        except (ValueError, OverflowError):
            raise DatasetError(f"{manifest}:{line}: box values must be finite numbers") from None
        if w <= 0 or h <= 0:
            raise DatasetError(f"{manifest}:{line}: box width and height must be positive")
        box = (x, y, w, h)
    return ManifestEntry(
        path=root / path,
        label=label,
        group=group,
        mask=root / mask_text if mask_text else None,
        box=box,
        line=line,
    )
