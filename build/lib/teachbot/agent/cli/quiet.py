"""The engines' native log lines kept off the terminal: :mod:`teachbot.perception.native` (the
library uses it where the models load; the console command at start)."""

from teachbot.perception.native import NATIVE_LINE, filter_native_stderr

__all__ = ["NATIVE_LINE", "filter_native_stderr"]
