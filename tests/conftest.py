"""Shared fixtures: where the real data lives, and small synthetic streams."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

SHARED_DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"


def shared_dataset(name: str) -> Path:
    """The folder of a real dataset in ../shared/data, or skip the test saying why."""
    folder = SHARED_DATA / name
    if not (folder / "manifest.csv").is_file():
        pytest.skip(f"needs the real dataset {folder} (../shared/data is absent here)")
    return folder


def passes_scenario(path: Path) -> None:
    """Run one scenario file and fail with its failures, or skip when its data is absent."""
    from teachbot.agent.harness.scenario import load_scenario, run_scenario

    scenario = load_scenario(path)
    if scenario.missing:
        pytest.skip(f"needs {scenario.missing[0]} (../shared/data is absent here)")
    result = run_scenario(scenario)
    assert result.status == "passed", "\n".join(result.failures)


def block_colour(patch: np.ndarray, mask: np.ndarray) -> str:
    """red | yellow | green | other | none: the median hue of a NICO block patch's saturated
    pixels (the pointing_nico labels name the block by colour)."""
    import cv2

    hsv = cv2.cvtColor(patch, cv2.COLOR_RGB2HSV)[mask.astype(bool)]
    hsv = hsv[hsv[:, 1] > 80]
    if len(hsv) == 0:
        return "none"
    hue = float(np.median(hsv[:, 0]))
    if hue < 12 or hue > 165:
        return "red"
    return "yellow" if hue < 35 else "green" if hue < 90 else "other"


@pytest.fixture
def blob_stream() -> tuple[np.ndarray, list[str]]:
    """Views of 8 objects as gaussian blobs in 16-d, interleaved, 40 views per object."""
    rng = np.random.default_rng(7)
    centres = rng.normal(scale=3.0, size=(8, 16))
    xs, ys = [], []
    for i in range(320):
        c = i % 8
        xs.append(np.abs(centres[c] + rng.normal(scale=0.5, size=16)))
        ys.append(f"object {c}")
    return np.array(xs), ys
