"""What the first request would pay for, paid while ``serve`` preloads (issue 26).

Measured in one perception process (``bench_startup.py --perceiver``: CPU time, a pointing_nico
point frame and a GestureIMT show frame, three fresh processes each; docs/embedding.md, "Start-
up"): after the models have run once on a blank frame and nothing else, the first frame costs
50-69 ms more than the next ones. Not for the landmark models: their first run on a hand or a
body costs what every run does (their interpreters are built when the graphs start), so no
image of a person is needed. What costs is the code that runs once hands are found: the target
search and the held-object segmentation (OpenCV builds its RGB->Lab tables on the first Lab
conversion; GrabCut, SLIC and numpy's lazily imported ``numpy.random`` pay their first call).
The earlier preload's blank frame also went through the speak-only candidate search, which
happened to warm all of it that can be measured (median +2 / +3 ms left).
:func:`warm_perceiver` runs each path on purpose (-3 / +2 ms), so that the warm-up does not
rest on what a blank frame happens to reach: the perceiver's own decision code
(:meth:`Perceiver.decide`, the functions a frame reaches) on a drawn scene with drawn
landmarks, since no installed package ships an image of a hand (matplotlib's Grace Hopper
portrait has a body, no hands) and the detectors find none in a drawing: a pointing hand over
coloured blocks, a fist holding a box up, and the blocks alone. The server pays its own firsts
too: unpickling a perception answer (importing its modules there, ~20 ms), the body decoders
(:func:`warm_decoders`) and the parser's first parse (up to ~25 ms, ``SharedAgent.preload``)."""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["warm_decoders", "warm_perceiver", "warm_scene"]

_SIZE = 60.0  # hand size in pixels (wrist to middle knuckle) of the drawn hands
#: Where each finger's knuckle sits, (along, across) the hand in hand sizes from the wrist.
_KNUCKLES = {
    "index": (1.0, 0.35),
    "middle": (1.0, 0.1),
    "ring": (0.95, -0.15),
    "pinky": (0.85, -0.4),
}
_THUMB = ((0.3, 0.4), (0.55, 0.6), (0.75, 0.75), (0.95, 0.85))


def _hand(wrist: tuple[float, float], towards: tuple[float, float], pointing: bool) -> Any:
    """21 MediaPipe-ordered landmarks of a right hand: the index extended (``pointing``) or
    every finger curled (a fist), in pixels and in metres."""
    from teachbot.perception.vision.body import HandObservation

    w = np.array(wrist, float)
    u = np.array(towards, float) / np.linalg.norm(towards)
    v = np.array([-u[1], u[0]])
    s = _SIZE
    points = [w]
    points += [w + s * (a * u + b * v) for a, b in _THUMB]
    for finger, (a, b) in _KNUCKLES.items():
        mcp = w + s * (a * u + b * v)
        steps = (0.45, 0.75, 1.0) if pointing and finger == "index" else (0.3, 0.15, -0.15)
        points += [mcp, *(mcp + s * t * u for t in steps)]
    pixels = np.array([[x, y, 0.0] for x, y in points])
    world = (pixels - pixels[0]) * (0.09 / s)
    return HandObservation("right", 0.95, pixels, world)


def warm_scene() -> tuple[np.ndarray, list[Any]]:
    """A drawn 640x480 table scene and the body observations to decide on it: a pointing
    hand, a fist holding a box up, and no hands (the speak-only candidates)."""
    import cv2

    from teachbot.perception.vision.body import BodyObservation

    rows = np.linspace(170, 120, 480)[:, None, None]
    frame = np.broadcast_to(rows, (480, 640, 3)).astype(np.uint8).copy()
    frame[300:] = (150, 120, 90)  # a wooden table top
    noise = np.random.default_rng(0).integers(-8, 9, frame.shape)
    frame = np.clip(frame.astype(int) + noise, 0, 255).astype(np.uint8)
    blocks = {(180, 380): (200, 30, 30), (300, 400): (220, 200, 30), (420, 380): (40, 160, 60)}
    for (x, y), colour in blocks.items():
        cv2.rectangle(frame, (x - 30, y - 25), (x + 30, y + 25), colour, -1)
    skin = (205, 150, 120)
    cv2.rectangle(frame, (470, 150), (600, 240), (40, 60, 190), -1)  # a box held up
    cv2.circle(frame, (540, 250), 35, skin, -1)  # the fist under it
    cv2.line(frame, (560, 470), (540, 260), skin, 40)  # its forearm
    cv2.line(frame, (420, 120), (380, 250), skin, 30)  # the pointing arm
    cv2.circle(frame, (380, 260), 30, skin, -1)
    pointing = _hand((380, 250), (-0.3, 1.0), pointing=True)
    fist = _hand((540, 280), (0.0, -1.0), pointing=False)
    bodies = [
        BodyObservation(0.0, 640, 480, (pointing,)),
        BodyObservation(0.0, 640, 480, (fist,)),
        BodyObservation(0.0, 640, 480),
    ]
    return frame, bodies


def warm_perceiver(perceiver: Any, frame: np.ndarray | None = None) -> list[Any]:
    """Run the models on ``frame`` (blank if None) and the decision code on the drawn scene.
    Returns what a frame's answer carries (the perception, its event, a target and the view
    cut from it): a perception process hands them to the server, whose first unpickling of
    them imports their modules there (~20 ms a first frame would pay otherwise)."""
    from dataclasses import replace

    from teachbot.perception.events import Interaction, InteractionKind

    models = frame if frame is not None else np.zeros((480, 640, 3), np.uint8)
    perception = perceiver.process(models, 0.0)
    made: list[Any] = [perception, perceiver.interaction_event(perception, models, "preload")]
    scene, bodies = warm_scene()
    for body in bodies:
        interaction, target = perceiver.decide(scene, body)
        if target is not None:
            view = target.view(scene, "preload")
            made += [
                replace(perception, target=target),
                Interaction(interaction.kind, 0.0, (view,)),
            ]
        elif interaction.kind is InteractionKind.NONE and not body.hands:
            for candidate in perceiver.candidates(scene, body):
                candidate.view(scene, "preload")
    return made


def warm_decoders() -> None:
    """The server's first JPEG, PNG and WAV body decodes (the image loader's and the audio
    reader's lazy imports, the codecs' first calls)."""
    import io
    import wave

    import cv2

    from teachbot.agent.service.inputs import decode_image, decode_wav

    scene, _ = warm_scene()
    for ext in (".jpg", ".png"):
        decode_image(cv2.imencode(ext, scene[:64, :64])[1].tobytes())
    buffer = io.BytesIO()
    with wave.open(buffer, "wb") as out:
        out.setnchannels(1)
        out.setsampwidth(2)
        out.setframerate(16000)
        out.writeframes(np.zeros(1600, np.int16).tobytes())
    decode_wav(buffer.getvalue())
