"""Vision: camera frames, the person's body and hands, the interaction type and the target patch.

Frames with timestamps come from :mod:`teachbot.perception.vision.frames` (files, videos,
``camera:N``);
:class:`~teachbot.perception.vision.perceiver.Perceiver` turns each into an interaction (point,
show,
none) and the object patch the gesture selects (``body``, ``interaction``, ``candidates``,
``targets``); ``autopatch`` does the same for dataset frames. The MediaPipe and OpenCV imports
stay inside the engine modules, so importing this package is light (docs/perception.md).
"""
