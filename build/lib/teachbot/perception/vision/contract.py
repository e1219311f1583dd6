"""The body-tracker contract, shipped with the library: what :class:`Perceiver` relies on.

:func:`check_body_tracker` runs one tracker over frames you give it (real camera frames: a
tracker that sees nothing in them cannot be judged) and checks every promise.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from teachbot.perception.vision.body import BodyObservation, BodyTracker

__all__ = ["ContractError", "check_body_tracker"]


class ContractError(AssertionError):
    """A tracker broke a promise of the contract (the message says which)."""


def _require(ok: bool, message: str) -> None:
    if not ok:
        raise ContractError(message)


def check_body_tracker(tracker: BodyTracker, frames: Sequence[np.ndarray]) -> None:
    """Raise :class:`ContractError` unless ``tracker`` keeps the contract on ``frames``:

    - ``setup()`` then ``observe(frame, t)`` gives a :class:`BodyObservation` with the frame's
      size and time, its hands most confident first, with 21 x 3 landmarks in frame pixels
      (within a margin of the frame), sides ``left``/``right``, scores in [0, 1];
    - a pose, when there is one, is 33 x 4 with visibilities in [0, 1];
    - at least one frame shows a hand (the frames are real ones with a person);
    - a frame that is not an image is a ``ValueError``; ``close()`` may be called twice.
    """
    name = type(tracker).__name__
    _require(isinstance(tracker, BodyTracker), f"{name} is not a BodyTracker")
    tracker.setup()
    seen_hand = False
    try:
        for i, frame in enumerate(frames):
            t = 0.1 * i
            obs = tracker.observe(frame, t)
            _require(
                isinstance(obs, BodyObservation), f"{name}.observe must give a BodyObservation"
            )
            h, w = frame.shape[:2]
            _require((obs.width, obs.height) == (w, h), f"{name}: observation size != frame size")
            _require(abs(obs.time - t) < 1e-9, f"{name}: observation time {obs.time} != {t}")
            scores = [hand.score for hand in obs.hands]
            _require(
                scores == sorted(scores, reverse=True), f"{name}: hands not most confident first"
            )
            for hand in obs.hands:
                seen_hand = True
                _require(hand.side in ("left", "right"), f"{name}: hand side {hand.side!r}")
                _require(0.0 <= hand.score <= 1.0, f"{name}: hand score {hand.score}")
                _require(hand.landmarks.shape == (21, 3), f"{name}: hand landmarks shape")
                xy = hand.landmarks[:, :2]
                margin = 0.5 * max(w, h)
                _require(
                    bool(((xy > -margin) & (xy < np.array([w, h]) + margin)).all()),
                    f"{name}: hand landmarks are not in frame pixels",
                )
            if obs.pose is not None:
                _require(obs.pose.shape == (33, 4), f"{name}: pose shape {obs.pose.shape}")
                vis = obs.pose[:, 3]
                _require(bool(((vis >= 0) & (vis <= 1)).all()), f"{name}: pose visibility range")
        _require(seen_hand, f"{name} saw no hand in {len(frames)} real frame(s)")
        try:
            tracker.observe("not an image", 0.0)  # type: ignore[arg-type]
        except ValueError:
            pass
        else:
            raise ContractError(f"{name}.observe accepted a string as a frame")
    finally:
        tracker.close()
        tracker.close()
