"""Dialogue: utterance understanding, the dialogue state machine and multimodal fusion (issue 3)."""

import logging as _logging

_logging.getLogger(__name__).addHandler(_logging.NullHandler())
