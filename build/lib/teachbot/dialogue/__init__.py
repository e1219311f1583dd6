"""The dialogue room: what the person meant, and what the robot does next.

``understanding`` (text -> intent and object name, from hassil templates in ``data/``),
``fusion`` (the intent together with the gestures around it), ``conversation`` (the state
machine, run by ``transitions``), ``replies`` and ``speech_grammar`` (the same templates as a
speech grammar). It uses ``teachbot.perception.events`` and ``memory`` but no engine, so it imports
light
and is tested without a camera, microphone or model (docs/dialogue.md).
"""
