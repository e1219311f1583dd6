"""Keeps the engines' native log lines off the user's terminal.

MediaPipe, TensorFlow Lite and libpng write straight to file descriptor 2 from C++ threads
(``INFO: Created TensorFlow Lite XNNPACK delegate``, ``W0000 ... inference_feedback_manager``,
``libpng warning: iCCP``), past Python's ``logging``; no environment variable silences them in
this MediaPipe build. So fd 2 is routed through a pipe: those lines go to the ``teachbot.native``
logger at DEBUG (``teachbot --verbose`` shows them), every other line, the program's own
included, reaches the terminal unchanged. The ``teachbot`` executable does this at start; the
library does it where the MediaPipe models load (``BodyTracker.setup``), so a program
embedding teachbot sees its own stderr only. ``TEACHBOT_NATIVE_STDERR=keep`` leaves fd 2 alone
(the native lines then reach it).
"""

from __future__ import annotations

import atexit
import contextlib
import logging
import os
import re
import sys
import threading

__all__ = ["NATIVE_LINE", "filter_native_stderr"]

logger = logging.getLogger("teachbot.native")

#: glog/absl lines (``W0000 00:00:...``, ``I1216 ...``), TFLite's and absl's banners, libpng
#: (its errors too: the image loader says once what is wrong, as an ImageError), and OpenCV's
#: ``[ WARN:0@0.8] global cap_v4l.cpp ...`` (a camera that will not open is then one error).
NATIVE_LINE = re.compile(
    rb"^(?:[IWEF]\d{4} \d\d:\d\d:\d\d|INFO: Created TensorFlow Lite|"
    rb"WARNING: All log messages before absl::InitializeLog|libpng (?:warning|error):|"
    rb"\[ ?(?:WARN|INFO):\d+@\d)"
)


def filter_native_stderr() -> None:
    """Route fd 2 through the filter for the rest of the process (idempotent; nothing with
    ``TEACHBOT_NATIVE_STDERR=keep``)."""
    if getattr(filter_native_stderr, "_installed", False):
        return
    if os.environ.get("TEACHBOT_NATIVE_STDERR", "").strip().lower() == "keep":
        return
    try:
        sys.stderr.flush()
        terminal = os.dup(2)
        read_end, write_end = os.pipe()
        os.dup2(write_end, 2)
        os.close(write_end)
    except OSError:  # no fd 2 (a daemon), nothing to protect
        return
    filter_native_stderr._installed = True  # type: ignore[attr-defined]

    def pump() -> None:
        with os.fdopen(read_end, "rb", buffering=0) as pipe:
            pending = b""
            while chunk := pipe.read(65536):
                pending += chunk
                *lines, pending = pending.split(b"\n")
                for line in lines:
                    _route(line + b"\n", terminal)
            if pending:
                _route(pending, terminal)

    thread = threading.Thread(target=pump, name="teachbot-stderr", daemon=True)
    thread.start()

    def drain() -> None:
        with contextlib.suppress(OSError, ValueError):
            sys.stderr.flush()
        os.dup2(terminal, 2)  # the pipe's last writer goes: the pump sees end of file
        thread.join(timeout=1.0)

    atexit.register(drain)


def _route(line: bytes, terminal: int) -> None:
    if NATIVE_LINE.match(line):
        logger.debug("%s", line.decode("utf-8", "replace").rstrip())
        return
    with contextlib.suppress(OSError):
        os.write(terminal, line)
