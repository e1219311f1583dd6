"""``teachbot demo``: a whole teaching session on a machine with no camera, microphone or network.

Nothing in it is a canned transcript. Every line the person says is synthesised by a real TTS
engine (flite or espeak-ng), read back with ``read_audio`` and streamed in 0.1 s chunks through
the agent's real recogniser (``agent.make_transcriber()``, via
:class:`teachbot.agent.session.Session`);
what the recogniser heard is what the agent gets. The objects are real photos: by default four
that ship inside installed dependencies (scikit-learn's flower and Chinese temple, matplotlib's
Grace Hopper portrait and gift box). Each object is shown as a *crop of one photo*: it is taught
on one crop and asked about on another, shifted and scaled crop of the same photo (or, with
``--dataset``, on two different views of one object from a manifest dataset).

The person adapts to the robot the way a teacher would: "yes" when it asks "am I right?" and
is right, "no, it is a ..." when it guesses wrong, the name when it asks what something is, and
one repetition when the robot did not understand a line.
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from teachbot.agent.config import TeachbotConfig
from teachbot.agent.core import Agent
from teachbot.agent.session import Session, SessionTurn
from teachbot.common import TeachbotError
from teachbot.perception.events import Interaction, InteractionKind, ObjectView
from teachbot.perception.speech import SAMPLE_RATE, read_audio, word_errors
from teachbot.perception.speech.microphone import CHUNK_SECONDS

__all__ = [
    "DEFAULT_VOICE",
    "DemoError",
    "DemoObject",
    "DemoReport",
    "Voice",
    "bundled_objects",
    "dataset_objects",
    "run_demo",
]

DEFAULT_VOICE = "flite:rms"
#: Spoken names for dataset objects whose labels are not words (obj017, o03, bball: not in
#: the recogniser's dictionary): names its open model recognises in flite's rms voice.
SPOKEN_NAMES = ("cup", "daisy", "church", "present", "palace", "photo")
_LEAD_IN = 0.4  # s of silence before each line (the show happens in it)
_TAIL = 0.8  # s of silence after it: more than the trailing silence that ends an utterance
_PAUSE = 1.0  # s between lines


class DemoError(TeachbotError, RuntimeError):
    """The demo cannot run (a missing TTS engine, a bad voice or dataset)."""


# -- the person's voice -------------------------------------------------------------------


@dataclass(frozen=True)
class Voice:
    """A TTS engine and voice, ``engine:voice`` (``flite:rms``, ``espeak-ng:en-us``)."""

    engine: str
    """``flite`` or ``espeak-ng``."""
    name: str
    """The engine's voice."""

    @classmethod
    def parse(cls, text: str) -> Voice:
        engine, _, name = text.partition(":")
        engine = {"espeak": "espeak-ng"}.get(engine, engine)
        if engine not in ("flite", "espeak-ng") or not name:
            raise DemoError(
                f"--voice {text!r}: expected flite:VOICE (rms, slt, awb, kal) or "
                "espeak-ng:VOICE (en-us, en-gb, ...)"
            )
        return cls(engine, name)

    def __str__(self) -> str:
        return f"{self.engine}:{self.name}"

    def check(self) -> None:
        if shutil.which(self.engine) is None:
            raise DemoError(
                f"the demo's voice {self} needs {self.engine} (apt install {self.engine}), "
                "or pick another with --voice (flite:rms, espeak-ng:en-us)"
            )
        if self.engine == "flite":
            # flite falls back to its default voice without a word: check the name first
            try:
                listed = subprocess.run(
                    ["flite", "-lv"], capture_output=True, text=True, timeout=10
                )
            except subprocess.TimeoutExpired:
                raise DemoError("flite -lv did not answer within 10 s") from None
            voices = listed.stdout.split(":", 1)[-1].split()
            if voices and self.name not in voices:
                raise DemoError(
                    f"--voice {self}: flite has no voice {self.name!r} (it has: "
                    + ", ".join(voices)
                    + ")"
                )

    def synthesise(self, text: str, path: Path) -> np.ndarray:
        """``text`` spoken into ``path``; returns it as 16 kHz mono int16."""
        if self.engine == "flite":
            command = ["flite", "-voice", self.name, "-t", text, "-o", str(path)]
        else:
            command = ["espeak-ng", "-v", self.name, "-w", str(path), text]
        try:
            done = subprocess.run(command, capture_output=True, text=True, timeout=30)
        except subprocess.TimeoutExpired:
            raise DemoError(f"{self} took over 30 s to say {text!r}") from None
        if done.returncode != 0 or not path.is_file() or path.stat().st_size == 0:
            detail = " ".join((done.stderr or done.stdout).split())[:200]
            raise DemoError(f"{self} cannot say {text!r} ({detail or 'no audio written'})")
        return read_audio(path)


# -- the objects --------------------------------------------------------------------------


@dataclass(frozen=True)
class DemoObject:
    """One object: its spoken name, the view it is taught on and the one it is asked about."""

    name: str
    """What the person calls it."""
    teach: np.ndarray
    """RGB view used to teach it."""
    query: np.ndarray
    """Another RGB view of it, for "what is this?"."""
    source: str
    """Where the views come from (for the printout and the log)."""
    teach_mask: np.ndarray | None = None
    """Object mask of the teach view (dataset views that have one)."""
    query_mask: np.ndarray | None = None
    """Object mask of the query view."""
    hard: np.ndarray | None = None
    """A third, harder view (a corner of the photo), where the robot may be unsure."""
    hard_mask: np.ndarray | None = None
    """Object mask of the hard view."""

    def view(self, which: str) -> tuple[np.ndarray, np.ndarray | None]:
        if which == "teach":
            return self.teach, self.teach_mask
        if which == "query":
            return self.query, self.query_mask
        if self.hard is None:
            raise DemoError(f"{self.name}: no hard view")
        return self.hard, self.hard_mask


def _crop(image: np.ndarray, x: float, y: float, w: float, h: float, scale: float) -> np.ndarray:
    import cv2

    height, width = image.shape[:2]
    x0, y0 = int(x * width), int(y * height)
    patch = image[y0 : y0 + int(h * height), x0 : x0 + int(w * width)]
    if scale != 1.0:
        size = (max(8, int(patch.shape[1] * scale)), max(8, int(patch.shape[0] * scale)))
        patch = cv2.resize(patch, size, interpolation=cv2.INTER_AREA)
    return np.ascontiguousarray(patch)


def bundled_photos() -> list[tuple[str, Path]]:
    """(name, file) of the photos that ship inside scikit-learn and matplotlib."""
    import matplotlib
    import sklearn

    sk = Path(sklearn.__file__).parent / "datasets" / "images"
    mpl = Path(matplotlib.__file__).parent / "mpl-data" / "sample_data"
    return [
        ("flower", sk / "flower.jpg"),
        ("temple", sk / "china.jpg"),
        ("portrait", mpl / "grace_hopper.jpg"),
        ("gift box", mpl / "Minduka_Present_Blue_Pack.png"),
    ]


def bundled_objects() -> list[DemoObject]:
    """Four objects, each crops of one photo: taught on a central crop, asked about on a crop
    shifted by a tenth of the photo and shrunk to 70%; the hard view is the photo's lower left
    quarter (measured: the robot is right on it, but for the temple and the gift box not sure
    enough to answer outright, so it asks)."""
    from teachbot.perception.vision.images import ImageError, load_image

    objects = []
    for name, path in bundled_photos():
        try:
            image = load_image(path)
        except ImageError as exc:
            raise DemoError(f"demo photo {name}: {exc}") from None
        objects.append(
            DemoObject(
                name,
                _crop(image, 0.15, 0.15, 0.6, 0.6, 1.0),
                _crop(image, 0.25, 0.25, 0.55, 0.55, 0.7),
                f"{path.parent.parent.name}/{path.parent.name}/{path.name}",
                hard=_crop(image, 0.0, 0.5, 0.5, 0.5, 1.0),
            )
        )
    return objects


def _dictionary() -> set[str] | None:
    """The words of pocketsphinx's bundled pronunciation dictionary (None: not found)."""
    try:
        import pocketsphinx

        path = Path(pocketsphinx.get_model_path()) / "en-us" / "cmudict-en-us.dict"
        with path.open(encoding="utf-8", errors="replace") as handle:
            return {line.split(" ", 1)[0].split("(")[0] for line in handle if line.strip()}
    except (ImportError, OSError):
        return None


def dataset_objects(folder: str | Path, count: int = 4) -> list[DemoObject]:
    """``count`` objects of a manifest dataset, spread over its labels: each taught on its
    first view and asked about on a view from another group (else the middle one); the hard
    view is one from a third group, when there is one."""
    from teachbot.memory.evaluation.dataset import load_manifest
    from teachbot.perception.vision.images import ImageError, crop_view, load_image, load_mask

    dataset = load_manifest(folder)
    labels = dataset.labels
    if len(labels) < 2:
        raise DemoError(f"--dataset {folder}: needs at least two objects, has {len(labels)}")
    step = max(1, len(labels) // count)
    chosen = labels[::step][:count]
    spare = iter(n for n in SPOKEN_NAMES if n not in chosen)
    words_known = _dictionary()
    objects = []
    for label in chosen:
        entries = [e for e in dataset.entries if e.label == label]
        first = entries[0]
        others = [e for e in entries if e.group != first.group] or entries[1:] or entries
        second = others[len(others) // 2]
        thirds = [e for e in entries if e.group not in (first.group, second.group)]
        views = []
        for entry in (first, second, *thirds[len(thirds) // 2 :][:1]):
            try:
                image = load_image(entry.path)
                mask = load_mask(entry.mask, image.shape[:2]) if entry.mask else None
            except ImageError as exc:
                raise DemoError(f"--dataset {folder}: {exc}") from None
            if entry.box is not None or mask is not None:
                image, mask = crop_view(image, entry.box, mask)
            views.append((image, mask))
        words = label.replace("_", " ").replace("-", " ").lower()
        speakable = words.replace(" ", "").isalpha() and len(words) >= 3
        if speakable and words_known is not None:
            speakable = all(w in words_known for w in words.split())
        spoken = words if speakable else next(spare)
        objects.append(
            DemoObject(
                spoken,
                views[0][0],
                views[1][0],
                f"{dataset.name}/{label} ({first.path.name}, {second.path.name})",
                views[0][1],
                views[1][1],
                views[2][0] if len(views) > 2 else None,
                views[2][1] if len(views) > 2 else None,
            )
        )
    return objects


# -- the session --------------------------------------------------------------------------


@dataclass
class DemoTurn:
    """One line the person said and what came of it."""

    said: str
    """The text given to the TTS."""
    expect_intent: str
    """What the line means."""
    expect_label: str | None
    """The object name in it, if any."""
    shown: str | None
    """Which view was shown with it."""
    heard: str | None = None
    """What the recogniser heard (None: nothing)."""
    intent: str | None = None
    """What the agent understood."""
    label: str | None = None
    """The name it understood."""
    reply: str = ""
    """What the robot said."""
    answer: str | None = None
    """The robot's recognition result."""
    state: str | None = None
    """The conversation's state afterwards."""
    latency_ms: float | None = None
    """End of speech to reply (recogniser latency + hear())."""
    time: float = 0.0
    """Session time the line started."""
    errors: list[str] = field(default_factory=list)
    """Input errors the agent reported."""

    @property
    def understood(self) -> bool:
        return self.intent == self.expect_intent and self.label == self.expect_label

    def as_dict(self) -> dict[str, Any]:
        return {
            "time": round(self.time, 2),
            "said": self.said,
            "shown": self.shown,
            "heard": self.heard,
            "intent": self.intent,
            "label": self.label,
            "expected": {"intent": self.expect_intent, "label": self.expect_label},
            "understood": self.understood,
            "reply": self.reply,
            "answer": self.answer,
            "latency_ms": round(self.latency_ms, 1) if self.latency_ms is not None else None,
            "errors": self.errors,
        }


@dataclass
class DemoReport:
    """The whole demo: its turns and the numbers."""

    voice: str
    """The person's TTS voice."""
    objects: list[str]
    """The objects' names and sources."""
    turns: list[DemoTurn] = field(default_factory=list)
    """Every line, in order."""
    answers: list[tuple[str, str | None]] = field(default_factory=list)
    """(truth, the robot's answer) for each question about a new view of a taught object."""
    corrections: int = 0
    """Wrong guesses the person corrected."""
    confirmations: int = 0
    """"yes" answers to the robot's "am I right?"."""
    known: list[str] = field(default_factory=list)
    """What the memory knows at the end."""
    errors: list[str] = field(default_factory=list)
    """Everything that went wrong."""
    seconds: float = 0.0
    """Wall-clock time of the session."""
    audio_seconds: float = 0.0
    """Speech audio (with pauses) streamed through the recogniser."""
    word_errors: int = 0
    """Word edit distance between what was said and what was heard, summed."""
    words: int = 0
    """Words said."""

    @property
    def understood(self) -> int:
        return sum(t.understood for t in self.turns)

    @property
    def right(self) -> int:
        return sum(truth == answer for truth, answer in self.answers)

    @property
    def latencies(self) -> list[float]:
        return [t.latency_ms for t in self.turns if t.latency_ms is not None]

    def as_dict(self) -> dict[str, Any]:
        latencies = self.latencies
        return {
            "voice": self.voice,
            "objects": self.objects,
            "commands_understood": [self.understood, len(self.turns)],
            "answers_right": [self.right, len(self.answers)],
            "corrections": self.corrections,
            "confirmations": self.confirmations,
            "median_reply_ms": round(statistics.median(latencies), 1) if latencies else None,
            "wer": round(self.word_errors / self.words, 4) if self.words else None,
            "known": self.known,
            "errors": self.errors,
            "seconds": round(self.seconds, 2),
            "audio_seconds": round(self.audio_seconds, 2),
        }

    def summary_lines(self) -> list[str]:
        latencies = self.latencies
        median = f"{statistics.median(latencies):.0f} ms" if latencies else "n/a"
        wer = f"{self.word_errors / self.words:.0%}" if self.words else "n/a"
        lines = [
            f"commands understood: {self.understood}/{len(self.turns)} "
            "(intent and object name right)",
            f"answers right: {self.right}/{len(self.answers)} (new views of taught objects)",
            f"corrections: {self.corrections}, confirmations: {self.confirmations}",
            f"median end-of-speech to reply: {median} (recogniser latency + hear())",
            f"word error rate: {wer} ({self.word_errors} errors in {self.words} words)",
            f"memory knows: {', '.join(self.known) or 'nothing'}",
            f"{self.audio_seconds:.1f} s of audio in {self.seconds:.1f} s",
        ]
        lines += [f"error: {e}" for e in self.errors] or ["errors: none"]
        return lines


def _a(name: str) -> str:
    return f"an {name}" if name[:1].lower() in "aeiou" else f"a {name}"


_TEACH = ("look, this is {a}", "this is {a}", "and this is {a}", "this one is {a}")


class _Person:
    """Says lines through the TTS and the recogniser, shows views, and reacts to the robot."""

    def __init__(
        self,
        session: Session,
        voice: Voice,
        workdir: Path,
        report: DemoReport,
        speaker: Any,
        emit: Callable[[DemoTurn], None],
    ) -> None:
        self.session = session
        self.voice = voice
        self.workdir = workdir
        self.report = report
        self.speaker = speaker
        self.emit = emit
        self.now = 0.0
        self._count = 0

    def say(
        self,
        text: str,
        intent: str,
        label: str | None = None,
        show: tuple[DemoObject, str] | None = None,
        retry: bool = True,
    ) -> DemoTurn:
        turn = self._say_once(text, intent, label, show)
        if self.session.agent.conversation.asked_to_repeat:
            return self._say_once(text, intent, label, None)  # "could you say it again?"
        if (
            intent == turn.intent == "teach"
            and label is not None
            and turn.state == "awaiting_confirmation"
        ):
            # "Did I hear that right: ...?" (the recogniser was unsure)
            if turn.label == label:
                self.report.confirmations += 1
                self.say("yes", "confirm", retry=False)
                return turn
            self.say("no", "deny", retry=False)
            return self.say(f"it is {_a(label)}", "teach", label, retry=False)
        if not retry or turn.understood:
            return turn
        if intent == turn.intent == "teach" and label is not None:
            # it learned a misheard name: correct it, as a teacher would
            self.report.corrections += 1
            return self.say(f"no, it is {_a(label)}", "correct", label, retry=False)
        if turn.state in ("idle", None):
            turn = self._say_once(text, intent, label, show)  # say it again, as people do
        return turn

    def _say_once(
        self, text: str, intent: str, label: str | None, show: tuple[DemoObject, str] | None
    ) -> DemoTurn:
        self._wait_for_robot()
        self._count += 1
        wav = self.workdir / f"said_{self._count:02d}.wav"
        speech = self.voice.synthesise(text, wav)
        audio = np.concatenate(
            [
                np.zeros(int(_LEAD_IN * SAMPLE_RATE), np.int16),
                speech,
                np.zeros(int(_TAIL * SAMPLE_RATE), np.int16),
            ]
        )
        shown = None
        turn = DemoTurn(text, intent, label, None, time=self.now)
        before = len(self.session.summary.turns)
        if show is not None:
            obj, which = show
            image, mask = obj.view(which)
            shown = f"{obj.name} ({which} view)"
            source = f"{obj.source}#{which}"
            view = ObjectView(source, image, mask, None, None)
            self.session.see(
                Interaction(InteractionKind.SHOW, self.now + 0.1, (view,), hand="right")
            )
        turn.shown = shown
        step = int(CHUNK_SECONDS * SAMPLE_RATE)
        for i in range(0, audio.size, step):
            self.session.feed_audio(self.now + i / SAMPLE_RATE, audio[i : i + step])
        self.now += audio.size / SAMPLE_RATE + _PAUSE
        self.session.tick(self.now - _PAUSE)
        new: list[SessionTurn] = self.session.summary.turns[before:]
        heard = [t for t in new if t.event == "utterance"]
        if heard:
            first = heard[0]
            turn.heard = " ".join(t.heard or "" for t in heard).strip()
            turn.intent, turn.label = first.intent, first.label
            turn.latency_ms = first.latency_ms
        turn.reply = " ".join(t.reply for t in new if t.reply)
        answers = [t.answer for t in new if t.answer is not None]
        turn.answer = answers[-1] if answers else None
        turn.state = self.session.agent.state
        turn.errors = [e for t in new for e in t.errors]
        self.report.word_errors += word_errors(_words(text), _words(turn.heard or ""))
        self.report.words += len(_words(text).split())
        if turn.heard is None:
            self.report.errors.append(f"nothing heard for {text!r}")
        self.report.errors += [f"{text!r}: {e}" for e in turn.errors]
        self.report.turns.append(turn)
        self.emit(turn)
        return turn

    def _wait_for_robot(self) -> None:
        """Turn-taking: the person waits until the robot has finished speaking."""
        if self.speaker is None:
            return
        deadline = time.monotonic() + 15.0
        while self.speaker.speaking() and time.monotonic() < deadline:
            time.sleep(0.02)

    def react(self, turn: DemoTurn, obj: DemoObject) -> None:
        """What a teacher says after the robot's answer about ``obj``."""
        name = obj.name
        if turn.state == "awaiting_confirmation":
            if turn.answer == name:
                self.say("yes", "confirm", retry=False)
                self.report.confirmations += 1
            else:
                self.say(f"no, it is {_a(name)}", "correct", name, retry=False)
                self.report.corrections += 1
        elif turn.state == "awaiting_label":
            self.say(f"it is {_a(name)}", "teach", name, retry=False)
        elif turn.answer is not None and turn.answer != name:
            self.say(f"no, it is {_a(name)}", "correct", name, retry=False)
            self.report.corrections += 1


def _words(text: str) -> str:
    return " ".join("".join(c for c in text.lower() if c.isalnum() or c in " '").split())


def run_demo(
    config: TeachbotConfig | None = None,
    *,
    voice: str = DEFAULT_VOICE,
    objects: Sequence[DemoObject] | None = None,
    memory: str | Path | None = None,
    tts: str | None = None,
    out: str | Path | None = None,
    on_turn: Callable[[DemoTurn], None] | None = None,
) -> DemoReport:
    """Run the teaching session; errors on the way are reported in the result, not raised
    (only a missing TTS engine or bad arguments raise DemoError)."""
    from teachbot.agent.voice import EspeakSpeaker, make_speaker

    config = config or TeachbotConfig()
    if config.speech.asr == "text":
        config = replace(config, speech=replace(config.speech, asr="pocketsphinx"))
    person_voice = Voice.parse(voice)
    person_voice.check()
    tts = tts or config.speech.tts
    objects = list(objects) if objects is not None else bundled_objects()
    if len(objects) < 2:
        raise DemoError("the demo needs at least two objects")
    report = DemoReport(str(person_voice), [f"{o.name}: {o.source}" for o in objects])
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="teachbot-demo-") as tmp:
        workdir = Path(out) if out is not None else Path(tmp)
        inputs = workdir / "said" if out is not None else workdir
        inputs.mkdir(parents=True, exist_ok=True)
        memory_path = Path(memory).expanduser() if memory is not None else Path(tmp) / "m.sqlite"
        log = workdir / "session.jsonl" if out is not None else None
        speaker: Any
        if out is not None and tts == "espeak":
            speaker = EspeakSpeaker(config.speech.voice, output=workdir / "replies")
        else:
            speaker = make_speaker(tts, config.speech.voice)
        speaker.setup()
        agent = Agent(config, memory_path=memory_path, log_path=log).setup()
        try:
            # Synthetic input runs faster than real time: the wall-clock gate would mute it.
            session = Session(agent, speaker=speaker, gate_audio=False)
            person = _Person(
                session, person_voice, inputs, report, speaker, on_turn or (lambda t: None)
            )
            _script(person, objects, report)
            session.finish()
            report.audio_seconds = session.summary.audio_seconds
            report.known = sorted(agent.memory.labels())
            person._wait_for_robot()
        finally:
            agent.close()
            speaker.close()
    report.seconds = time.perf_counter() - started
    return report


def _script(person: _Person, objects: Sequence[DemoObject], report: DemoReport) -> None:
    """Teach all but the last object; ask about the last one before it is taught (the robot
    cannot know it: the person names it); ask about a new view of every object, then about a
    harder view of every second one."""
    *taught, unknown = objects
    for i, obj in enumerate(taught):
        text = _TEACH[i % len(_TEACH)].format(a=_a(obj.name))
        person.say(text, "teach", obj.name, show=(obj, "teach"))
    turn = person.say("what is this?", "query", show=(unknown, "teach"))
    person.react(turn, unknown)
    for obj in objects:
        turn = person.say("what is this?", "query", show=(obj, "query"))
        report.answers.append((obj.name, turn.answer))
        person.react(turn, obj)
    for obj in objects[1::2]:
        if obj.hard is not None:
            turn = person.say("what is this?", "query", show=(obj, "hard"))
            report.answers.append((obj.name, turn.answer))
            person.react(turn, obj)
    person.say("what do you know?", "list")
