"""Perception: images and view descriptors (body, hands, gestures and speech come next)."""

import logging as _logging

_logging.getLogger(__name__).addHandler(_logging.NullHandler())
