"""Reading the dialogue's YAML data files: the bundled ones by language, or a file of your own."""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Any

import yaml

__all__ = ["read_mapping"]


def read_mapping(
    kind: str, language: str, path: Path | None, error: type[ValueError]
) -> tuple[str, dict[str, Any]]:
    """(source, mapping) of ``dialogue/data/<kind>_<language>.yaml`` or of ``path``.

    Every problem is an ``error`` naming the file: unreadable, not YAML, not a mapping.
    """
    if path is not None:
        source = str(path)
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise error(f"{source}: cannot read the {kind} file ({exc})") from None
    else:
        name = f"{kind}_{language}.yaml"
        source = f"dialogue/data/{name}"
        try:
            text = resources.files("teachbot.dialogue").joinpath("data", name).read_text("utf-8")
        except FileNotFoundError:
            raise error(f"no {kind} for language {language!r}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise error(f"{source}: not valid YAML ({exc})") from None
    if not isinstance(data, dict):
        raise error(f"{source}: the {kind} file must be a mapping")
    return source, data
