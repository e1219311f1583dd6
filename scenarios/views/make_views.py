"""Draw the small synthetic object views the data-free scenarios use.

They are stand-ins, not data: flat-coloured shapes on a grey table, three views each (shifted,
rotated, lit differently), so that colour descriptors tell them apart the way they tell real
objects apart. Scenarios on real images use ../shared/data (and are skipped without it).
Run: python scenarios/views/make_views.py  (writes the PNGs beside this file).
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

OBJECTS = {
    # name: (RGB colour, shape)
    "apple": ((200, 30, 35), "circle"),
    "pear": ((150, 190, 60), "pear"),
    "banana": ((235, 210, 50), "ellipse"),
    "mug": ((40, 70, 190), "mug"),
    "ball": ((245, 130, 20), "circle"),
    "box": ((140, 90, 50), "rect"),
    "cup": ((240, 240, 235), "mug"),
    "plum": ((90, 30, 110), "circle"),
}


def draw(
    colour: tuple[int, int, int], shape: str, view: int, rng: np.random.Generator
) -> np.ndarray:
    size = 96
    image = np.full((size, size, 3), (120, 118, 115), np.uint8)
    centre = (48 + (view - 1) * 6, 50 - (view - 1) * 4)
    light = 1.0 + 0.04 * (view - 1)
    c = tuple(int(min(255, v * light)) for v in colour)
    if shape == "circle":
        cv2.circle(image, centre, 38, c, -1)
    elif shape == "pear":
        cv2.circle(image, (centre[0], centre[1] + 12), 32, c, -1)
        cv2.circle(image, (centre[0], centre[1] - 20), 20, c, -1)
    elif shape == "ellipse":
        cv2.ellipse(image, centre, (46, 24), 20 + 25 * view, 0, 360, c, -1)
    elif shape == "rect":
        cv2.rectangle(
            image, (centre[0] - 40, centre[1] - 32), (centre[0] + 40, centre[1] + 32), c, -1
        )
    elif shape == "mug":
        cv2.rectangle(
            image, (centre[0] - 30, centre[1] - 36), (centre[0] + 22, centre[1] + 36), c, -1
        )
        cv2.ellipse(image, (centre[0] + 24, centre[1]), (14, 18), 0, -90, 90, c, 7)
    noise = rng.normal(0, 3, image.shape)
    return np.clip(image.astype(np.float64) + noise, 0, 255).astype(np.uint8)


def main() -> None:
    out = Path(__file__).parent
    rng = np.random.default_rng(0)
    for name, (colour, shape) in OBJECTS.items():
        for view in (1, 2, 3):
            image = draw(colour, shape, view, rng)
            cv2.imwrite(str(out / f"{name}_{view}.png"), cv2.cvtColor(image, cv2.COLOR_RGB2BGR))


if __name__ == "__main__":
    main()
