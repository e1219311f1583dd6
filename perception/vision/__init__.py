"""Vision: camera frames, the person's body and hands, the interaction type and the target patch.

One stream of frames goes in (:mod:`perception.vision.frames`, the camera in
:mod:`perception.vision.camera`); :class:`~perception.vision.perceiver.Perceiver` turns each into
an interaction (point, show, none) and the object patch the gesture selects. The MediaPipe and
OpenCV imports stay inside the engine modules, so importing this package is light.
"""
