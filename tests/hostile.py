"""Hostile inputs for the fault and fuzz suites (issue 27): generated, seeded, never canned.

Used by ``tests/test_fuzz.py`` (a short form, in CI) and ``benchmarks/bench_hostile.py`` (the
long form: 400+ CLI cases, 2,000 WAVs, 1,000 images, 5,000 texts). Each ``run_*`` returns an
:class:`Outcome`: how many inputs were accepted, refused with the project's own error
(:class:`teachbot.common.TeachbotError`), and the foreign exceptions, tracebacks and slow
cases found (the targets: none).
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import os
import random
import struct
import time
import traceback
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from teachbot.common import TeachbotError

#: A CLI case must be refused within this many seconds ("within a few seconds").
CLI_SECONDS = 5.0


@dataclass
class Outcome:
    """What a suite found."""

    accepted: int = 0
    refused: int = 0
    foreign: list[str] = field(default_factory=list)
    """``case: ExceptionType: message`` of every exception that is not the project's own, and
    every CLI case that was not one line and exit 2 (or changed the memory, or was slow)."""
    slowest: float = 0.0

    @property
    def total(self) -> int:
        return self.accepted + self.refused + len(self.foreign)

    def row(self, name: str) -> str:
        return (
            f"| {name} | {self.total} | {self.accepted} | {self.refused} | {len(self.foreign)} "
            f"| {self.slowest * 1e3:.0f} |"
        )


def _call(outcome: Outcome, case: str, call: Callable[..., Any], *args: Any) -> None:
    started = time.perf_counter()
    try:
        call(*args)
        outcome.accepted += 1
    except TeachbotError:
        outcome.refused += 1
    except Exception as exc:  # the finding: anything else is a bug
        outcome.foreign.append(f"{case}: {type(exc).__name__}: {str(exc)[:120]}")
    outcome.slowest = max(outcome.slowest, time.perf_counter() - started)


# -- WAV files ----------------------------------------------------------------------------


def base_wav() -> bytes:
    """A real 16 kHz mono 16-bit WAV (0.5 s of a tone), written by the stdlib's wave."""
    import wave

    buffer = io.BytesIO()
    with wave.open(buffer, "wb") as out:
        out.setnchannels(1)
        out.setsampwidth(2)
        out.setframerate(16000)
        tone = (np.sin(np.arange(8000) * 0.2) * 8000).astype("<i2")
        out.writeframes(tone.tobytes())
    return buffer.getvalue()


def mutate(data: bytes, rng: random.Random, header: int = 64) -> bytes:
    """One hostile variant: bytes flipped (mostly in the header), a 32-bit field set to an
    extreme, truncated, or extended with garbage."""
    out = bytearray(data)
    kind = rng.random()
    if kind < 0.45:
        for _ in range(rng.randint(1, 8)):
            at = rng.randrange(min(header, len(out)) if rng.random() < 0.8 else len(out))
            out[at] = rng.randrange(256)
    elif kind < 0.7:
        at = rng.randrange(0, max(1, min(header, len(out) - 4)))
        value = rng.choice([0, 1, 0x7FFFFFFF, 0xFFFFFFFF, 0xFFFFFFF0, rng.randrange(1 << 32)])
        out[at : at + 4] = struct.pack("<I", value)
    elif kind < 0.85:
        del out[rng.randrange(len(out)) :]
    else:
        out += bytes(rng.randrange(256) for _ in range(rng.randint(1, 256)))
    return bytes(out)


def run_wavs(folder: Path, count: int, seed: int = 0) -> Outcome:
    """``teachbot.read_audio`` on ``count`` mutated WAVs."""
    from teachbot import read_audio

    rng, base, outcome = random.Random(seed), base_wav(), Outcome()
    path = folder / "fuzz.wav"
    for i in range(count):
        path.write_bytes(mutate(base, rng))
        _call(outcome, f"wav {i}", read_audio, path)
    return outcome


# -- images -------------------------------------------------------------------------------


def base_images() -> list[bytes]:
    """A real PNG and a real JPEG (an object view), encoded by OpenCV."""
    import cv2

    rng = np.random.default_rng(0)
    image = np.clip(rng.normal(120, 40, (48, 64, 3)), 0, 255).astype(np.uint8)
    return [cv2.imencode(ext, image)[1].tobytes() for ext in (".png", ".jpg")]


def run_images(count: int, seed: int = 0) -> Outcome:
    """The service's image decoder (``decode_image``: the one image loader behind ``/frames``,
    ``/views``, ``memory learn``) on ``count`` mutated PNGs and JPEGs."""
    from teachbot.agent.service.inputs import decode_image

    rng, bases, outcome = random.Random(seed), base_images(), Outcome()
    for i in range(count):
        data = mutate(bases[i % 2], rng, header=128)
        _call(outcome, f"image {i}", decode_image, data)
    return outcome


# -- text ---------------------------------------------------------------------------------

_PIECES = [
    "this is a ", "what is this", "forget the ", "no, it's a ", "is this a ", "mug", "red block",
    "\u200b", "\u200b\u200b", "\ufeff", "\u202e", "\x00", "\x1b[31m", "\n", "\r\n", "\t",
    "\ud800", "\udcff", "\U0001f600", "e\u0301", "ǅ", "ß", "İ", "ﬁ", "日本", "مرحبا", "%s%n",
    "{}", "'; DROP TABLE labels; --", "<script>", "../../etc/passwd", "9" * 50, " " * 40,
]  # fmt: skip


def hostile_texts(count: int, seed: int = 0) -> Iterator[str]:
    """Utterances glued from dialogue phrases and hostile pieces (lone surrogates, controls,
    zero-width and bidi characters, NUL, long runs), plus random code points."""
    rng = random.Random(seed)
    for i in range(count):
        if i % 5 == 4:
            yield "".join(chr(rng.randrange(0x110000)) for _ in range(rng.randint(1, 40)))
        else:
            yield "".join(rng.choice(_PIECES) for _ in range(rng.randint(1, 6)))


def run_texts(memory: Path, count: int, seed: int = 0) -> Outcome:
    """``Agent.hear`` (with an object shown before every 3rd utterance, so that teaches learn)
    on ``count`` hostile texts; the memory must still read afterwards."""
    from teachbot import Agent, Interaction, InteractionKind, ObjectView, TeachbotConfig, Utterance
    from teachbot.agent.config import SpeechConfig

    config = TeachbotConfig(speech=SpeechConfig(asr="text"))
    outcome = Outcome()
    rng = np.random.default_rng(seed)
    with Agent(config, memory_path=memory).setup() as agent:
        for i, text in enumerate(hostile_texts(count, seed)):
            now = float(i)
            if i % 3 == 0:
                image = rng.integers(0, 255, (24, 24, 3), dtype=np.uint8)
                shown = Interaction(InteractionKind.SHOW, now, (ObjectView(f"v{i}", image),))
                _call(outcome, f"view {i}", agent.see, shown)
            heard = Utterance(text, now + 0.2, now + 0.5)
            _call(outcome, f"text {i} {text[:30]!r}", agent.hear, heard)
        _call(outcome, "memory read back", agent.memory.labels)
    return outcome


# -- the CLI ------------------------------------------------------------------------------


def hostile_files(folder: Path) -> dict[str, Path]:
    """Files no teachbot command should take: each name says what it is."""
    folder.mkdir(parents=True, exist_ok=True)
    deep = "[" * 5000 + "]" * 5000
    files: dict[str, bytes] = {
        "not-utf8": b"dialogue:\n  language: \xff\xfe\n",
        "deep-list": deep.encode(),
        "deep-map": ("a: " * 3000 + "1").encode(),
        "deep-flow-map": ("{a: " * 5000 + "1" + "}" * 5000).encode(),
        "alias-bomb": "\n".join(
            ['a: &a ["x", "x", "x", "x", "x", "x", "x", "x", "x"]']
            + [
                f"{n}: &{n} [{', '.join([f'*{p}'] * 9)}]"
                for p, n in zip("abcdefgh", "bcdefghi", strict=True)
            ]
        ).encode(),
        "nul-bytes": b"name: a\x00b\nturns: []\n",
        "binary": bytes(range(256)) * 4,
        "top-list": b"- 1\n- 2\n",
        "huge-float": b"memory:\n  unknown_threshold: 1e999\n",
        "cap-zero": b"memory:\n  cap: 0\n",
        "bad-choice": b"speech:\n  asr: nonsense\n",
        "nan": b"memory:\n  unknown_threshold: .nan\n",
        "unknown-key": b"nonsense: 1\n",
        "tabs": b"memory:\n\tcap: 3\n",
        "wait-400-digits": (b"name: w\nturns:\n  - wait: " + b"9" * 400 + b"\n"),
        "wait-negative": b"name: w\nturns:\n  - wait: -1\n",
        "wait-inf": b"name: w\nturns:\n  - wait: .inf\n",
        "say-number": b"name: w\nturns:\n  - say: 12\n",
        "big": b"# " + b"x" * (5 * 1024 * 1024) + b"\n",
        "png-garbage": b"\x89PNG\r\n\x1a\n" + bytes(200),
        "jpeg-garbage": b"\xff\xd8\xff" + bytes(100),
        "wav-fmt-4gb": base_wav()[:16] + struct.pack("<I", 0xFFFFFFF0) + base_wav()[20:],
        "wav-data-4gb": base_wav()[:40] + struct.pack("<I", 0xFFFFFFF0) + base_wav()[44:],
        "wav-truncated": base_wav()[:30],
        "wav-rate-0": base_wav()[:24] + struct.pack("<I", 0) + base_wav()[28:],
    }
    grammar = folder / "grammar-not-utf8.yaml"
    grammar.write_bytes(b"intents:\n  \xff\xfe: 1\n")
    files["config-grammar-not-utf8"] = f"dialogue:\n  grammar: {grammar}\n".encode()
    files["config-grammar-deep"] = f"dialogue:\n  grammar: {folder / 'deep-list'}\n".encode()
    files["config-grammar-dev-zero"] = b"dialogue:\n  grammar: /dev/zero\n"
    out = {}
    for name, data in files.items():
        path = folder / name
        path.write_bytes(data)
        out[name] = path
    (folder / "a-folder").mkdir(exist_ok=True)
    out["a-folder"] = folder / "a-folder"
    out["dev-zero"] = Path("/dev/zero")
    out["missing"] = folder / "no-such-file"
    return out


def cli_cases(folder: Path, memory: Path, image: Path) -> list[list[str]]:
    """Command lines that must each end in exit 2 with one line on stderr, leaving ``memory``
    (a memory holding one object) unchanged. Every hostile file in every slot that reads a
    file, hostile labels, paths, URLs and numbers."""
    files = hostile_files(folder)
    m = ["--memory", str(memory)]
    cases: list[list[str]] = []
    for path in files.values():
        p = str(path)
        cases += [
            ["--config", p, "parse", "hi"],
            ["scenario", p],
            ["memory", *m, "learn", "--label", "mug", p],
            ["memory", *m, "recognize", p],
            ["memory", *m, "import", p],
            ["memory", "--memory", p, "forget", "mug"],
            ["memory", *m, "--config", p, "list"],
            ["transcribe", "--config", p, str(image)],
            ["replay", "--audio", p],
            ["eval", "--dataset", p],
            ["memory", *m, "learn", "--label", "cup", str(image), "--mask", p],
        ]
    # (zero-width, control and 5,000-character labels are the memory's check_label's to refuse:
    # issue 27 item 10, another room's)
    labels = ["mug\udcff", "\udcff", "", "   ", "mug\ud800", "\udcff\udcfe"]
    for label in labels:
        cases += [
            ["memory", *m, "learn", "--label", label, str(image)],
            ["memory", *m, "forget", label],
            ["memory", *m, "relabel", "mug", label],
            ["memory", *m, "show", label],
        ]
        if label.strip():
            cases.append(["parse", "this is a", label])
    cases += [
        ["memory", *m, "forget", "no such"],
        ["memory", *m, "relabel", "no such", "cup"],
        ["memory", *m, "relabel", "mug", "mug"],
        ["memory", *m, "show", "no such"],
        ["memory", *m, "export", str(memory)],
        ["memory", *m, "learn", "--label", "cup", str(image), "--box", "1,2,3"],
        ["memory", *m, "learn", "--label", "cup", str(image), "--box", "0,0,0,0"],
        ["memory", *m, "learn", "--label", "cup", str(image), "--box", "9" * 5000 + ",0,1,1"],
        ["memory", *m, "learn", "--label", "cup", str(image), "--mask", str(folder / "binary")],
    ]
    for bad in (
        "~nosuchuser/x", "", "postgresql://u:secret@127.0.0.1:99999/db",
        "postgresql://u:secret@[::1/db", "postgresql://u@127.0.0.1:1/db?password=secret",
        "postgresql://u@127.0.0.1:1/db?bogus=1", str(folder / "a-folder"), "/dev/zero",
    ):  # fmt: skip
        cases += [["memory", "--memory", bad, "list"], ["memory", "--memory", bad, "forget", "x"]]
    for option in ("--k", "--n", "--jobs", "--cap", "--seed", "--fractions"):
        for value in ("-1", "0", "9" * 5000, "x", "nan", "1e999", "2"):
            if option == "--fractions" and value in ("1e999",):
                continue
            if (option, value) in (("--cap", "2"), ("--k", "2"), ("--n", "2"), ("--jobs", "2")):
                continue
            if option == "--seed" and value in ("-1", "0", "2"):
                continue
            cases.append(["eval", "--dataset", str(folder / "a-folder"), option, value])
    for uri in (
        "tcp://127.0.0.1:99999", "tcp://127.0.0.1:-1", "tcp://127.0.0.1:x", "tcp://[::1",
        "tcp://0.0.0.0:0", "tcp://:1", "http://127.0.0.1:1", "tcp://10.0.0.1:0", "",
    ):  # fmt: skip
        cases.append(["wyoming", "--uri", uri, *m])
        cases.append(["serve", "--port", "0", "--wyoming", uri, *m])
    for extra in (
        ["--host", "0.0.0.0"], ["--port", "70000"], ["--port", "-1"], ["--perceivers", "0"],
        ["--token", ""], ["--token", " "], ["--perceiver-nice", "99"],
    ):  # fmt: skip
        cases.append(["serve", "--port", "0", *extra, *m])
    return cases


def _digest(memory: Path) -> str:
    h = hashlib.sha256()
    for suffix in ("", "-wal"):
        part = memory.with_name(memory.name + suffix)
        if part.exists():
            h.update(part.read_bytes())
    return h.hexdigest()


def run_cli(
    cases: list[list[str]], memory: Path, deadline: float = CLI_SECONDS
) -> tuple[Outcome, list[str]]:
    """Each case through the CLI's ``main(argv)`` in this process: exit 2, exactly one line
    ``teachbot: error: ...`` on stderr, no traceback, within ``deadline`` s, ``memory``
    unchanged. Returns the outcome and the error lines (to check what they say)."""
    from teachbot.agent.cli import main

    outcome, lines = Outcome(), []
    before = _digest(memory)
    for argv in cases:
        err, out = io.StringIO(), io.StringIO()
        started = time.perf_counter()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
            try:
                code: Any = main(list(argv))
            except BaseException:  # a traceback the person would see
                code = "traceback: " + traceback.format_exc().strip().splitlines()[-1]
        took = time.perf_counter() - started
        outcome.slowest = max(outcome.slowest, took)
        text = err.getvalue().strip().splitlines()
        problem = None
        if code != 2:
            problem = f"exit {code}"
        elif len(text) != 1 or not text[0].startswith("teachbot: error: "):
            problem = f"stderr {text[:3]}"
        elif took > deadline:
            problem = f"{took:.1f} s"
        elif _digest(memory) != before:
            problem = "the memory changed"
            before = _digest(memory)
        if problem is None:
            outcome.refused += 1
            lines.append(text[0])
        else:
            outcome.foreign.append(f"{argv!r}: {problem}")
    return outcome, lines


def env_for(tmp: Path) -> dict[str, str]:
    """Environment of a CLI child whose caches and data stay in ``tmp``."""
    return {
        **os.environ,
        "TEACHBOT_CACHE_DIR": str(tmp / "cache"),
        "XDG_DATA_HOME": str(tmp / "data"),
    }
