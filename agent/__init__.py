"""teachbot's composition layer: configuration and the CLI (the Agent and sessions come next)."""

import logging as _logging

_logging.getLogger(__name__).addHandler(_logging.NullHandler())
