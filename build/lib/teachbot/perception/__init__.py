"""The senses: what was said and what the person did, as messages for the dialogue.

``events`` holds the messages every stage shares (``Utterance``, ``Interaction``,
``ObjectView``); ``vision`` turns camera frames into interactions and object patches,
``speech`` audio into utterances, ``descriptors`` object patches into vectors. Engines (MediaPipe,
OpenCV, pocketsphinx, vosk, torch) are imported only when set up, so this package imports light.
It uses ``memory`` only for the error base (docs/perception.md, docs/speech.md).
"""
