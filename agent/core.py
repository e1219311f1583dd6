"""The agent: wires understanding, fusion, the conversation and the object memory.

Feed it events (what was said, what a detector saw) and it returns what it decided as a
:class:`TurnResult`. ``__init__`` only configures; :meth:`Agent.setup` loads the grammar, opens
the memory and the descriptor; :meth:`Agent.hear`, :meth:`Agent.see` and :meth:`Agent.tick`
never block on a device. Every event and decision goes to the session log when one is set.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from teachbot.agent.config import TeachbotConfig
from teachbot.agent.paths import memory_path as resolve_memory_path
from teachbot.agent.paths import whisper_cache_dir
from teachbot.agent.session_log import SessionLog
from teachbot.agent.views import ViewDescriber
from teachbot.dialogue.conversation import Conversation
from teachbot.dialogue.fusion import GestureWindow, Mode
from teachbot.dialogue.machine import State
from teachbot.dialogue.records import Decision, DialogueMemory, MemoryChange
from teachbot.dialogue.replies import Replies, Reply
from teachbot.dialogue.turns import TurnOutcome, TurnTaker
from teachbot.dialogue.understanding import Intent, Parse, UtteranceParser
from teachbot.memory.distances import auto_distance
from teachbot.memory.learners import learner_params
from teachbot.perception.events import Interaction, InteractionKind, ObjectView, Utterance

if TYPE_CHECKING:
    from teachbot.memory.persistence import PersistentMemory
    from teachbot.perception.vision.perceiver import Perceiver

__all__ = ["MAX_STREAMS", "Agent", "AgentError", "TurnResult", "open_memory"]

#: Camera streams ``Agent.see_frame`` keeps a tracking perceiver for (each holds its own
#: models); a new stream beyond them closes the one least recently seen.
MAX_STREAMS = 4


class AgentError(RuntimeError):
    """The agent was used before setup() or after close()."""


@dataclass(frozen=True)
class TurnResult:
    """What one event did."""

    event: str
    """``utterance``, ``interaction`` or ``tick``."""
    time: float
    """Session time of the event (seconds)."""
    parse: Parse | None = None
    """What the utterance was understood as (utterances only)."""
    mode: Mode | None = None
    """What fusion decided (utterances only)."""
    decisions: tuple[Decision, ...] = ()
    """The machine's steps this event caused (a timeout, then the turn itself)."""
    errors: tuple[str, ...] = ()
    """Bad input met on the way (a missing view file, an empty utterance); the agent goes on."""
    timings_ms: dict[str, float] = field(default_factory=dict)
    """parse, describe (descriptors), decide (fusion, machine and memory), perceive."""
    interaction: InteractionKind | None = None
    """The interaction reported (interaction events only)."""

    @property
    def replies(self) -> tuple[Reply, ...]:
        return tuple(r for d in self.decisions for r in d.replies)

    @property
    def changes(self) -> tuple[MemoryChange, ...]:
        return tuple(c for d in self.decisions for c in d.changes)

    @property
    def answer(self) -> str | None:
        """The recognition result the robot gave this turn, if any."""
        for decision in reversed(self.decisions):
            if decision.answer is not None:
                return decision.answer
        return None

    @property
    def state(self) -> str | None:
        return self.decisions[-1].state if self.decisions else None

    @property
    def text(self) -> str:
        """Everything the robot says, in order."""
        return " ".join(r.text for r in self.replies)

    def to_dict(self, state: str | None = None) -> dict[str, Any]:
        """The one wire form of a turn (the service's answers and events, the session log,
        scenario reports, ``replay --json``, Wyoming's context): the interfaces' ``intent``,
        ``label``, ``reply``, ``answer`` and ``state`` first, then the details. ``state`` is
        the dialogue state to report when the turn made no decision."""
        parse = self.parse
        return {
            "intent": str(parse.intent) if parse is not None else None,
            "label": parse.label if parse is not None else None,
            "reply": self.text,
            "answer": self.answer,
            "state": str(self.state or state) if (self.state or state) else None,
            "event": self.event,
            "time": round(self.time, 3),
            "mode": str(self.mode) if self.mode is not None else None,
            "interaction": str(self.interaction) if self.interaction is not None else None,
            "parse": None
            if parse is None
            else {**parse.as_dict(), "kind": parse.kind, "wrong_label": parse.wrong_label},
            "decisions": [d.to_dict() for d in self.decisions],
            "changes": [c.to_dict() for c in self.changes],
            "errors": list(self.errors),
            "ms": {k: round(v, 3) for k, v in self.timings_ms.items()},
        }


def memory_distance(config: TeachbotConfig) -> str:
    """The memory's metric: the config's, or the descriptor's own for ``auto``."""
    m = config.memory
    return auto_distance(config.descriptor.name) if m.distance == "auto" else m.distance


def open_memory(
    path: Path | str, config: TeachbotConfig, write: bool = True, check_descriptor: bool = True
) -> PersistentMemory:
    """The memory at ``path`` (a file, or a ``postgresql://`` URL: the fleet's shared memory);
    a new one takes its learner and descriptor from the config.

    ``check_descriptor`` refuses an existing memory made with another descriptor than the
    config's (the agent needs that; ``teachbot memory list`` does not)."""
    from teachbot.agent.paths import is_memory_url

    m = config.memory
    descriptor = config.descriptor.name
    params = learner_params(
        m.learner,
        distance=memory_distance(config),
        unknown_threshold=m.unknown_threshold,
        cap=m.cap,
        n=m.n,
        k=m.k,
    )
    options: dict[str, Any] = {
        "learner": m.learner,
        "params": params,
        "descriptor": descriptor if check_descriptor else None,
        "check_learner": False,
        "read_only": not write,
    }
    if is_memory_url(path):
        from teachbot.agent.paths import replica_path
        from teachbot.memory.postgres import PostgresMemory

        replica = replica_path(str(path), config)
        return PostgresMemory.open(str(path), new_descriptor=descriptor, replica=replica, **options)
    from teachbot.memory.store import MemoryStore

    return MemoryStore.open(path, synchronous=m.synchronous, new_descriptor=descriptor, **options)


class Agent:
    """The conversational teaching agent."""

    def __init__(
        self,
        config: TeachbotConfig | None = None,
        *,
        memory_path: str | Path | None = None,
        log_path: str | Path | None = None,
        memory: DialogueMemory | None = None,
    ) -> None:
        """``memory`` may be any object memory (a bare learner in tests); otherwise the SQLite
        memory at ``memory_path`` (default: the config's) is opened by :meth:`setup`."""
        self.config = config or TeachbotConfig()
        d = self.config.dialogue
        self.memory_path: Path | str | None = (
            resolve_memory_path(memory_path, self.config)
            if memory is None or memory_path is not None
            else None
        )
        log = log_path if log_path is not None else self.config.session.log
        self.log_path = Path(log).expanduser() if log is not None else None
        self.window = GestureWindow(d.gesture_before, d.gesture_after)
        self.settings = d
        self.parser = UtteranceParser(d.language, d.grammar, d.lexicon, d.lexicon_path)
        self.replies = Replies(d.language, d.replies, d.seed)
        self._memory: DialogueMemory | None = memory
        self._owns_memory = memory is None
        self.describer = ViewDescriber.from_config(self.config)
        self._conversation: Conversation | None = None
        self._turns: TurnTaker | None = None
        self._log: SessionLog | None = None
        self._perceiver: Perceiver | None = None  # still frames
        self._streams: dict[str, Perceiver] = {}  # camera stream -> its tracking perceiver
        self._stream_times: dict[str, float] = {}  # stream -> its last frame's time
        self._known: tuple[str, ...] = ()

    @property
    def memory(self) -> DialogueMemory:
        """The object memory (opened by :meth:`setup`)."""
        if self._memory is None:
            raise AgentError("the agent has no memory before setup() or after close()")
        return self._memory

    # -- life cycle -----------------------------------------------------------------------

    def setup(self) -> Agent:
        """Load the grammar and replies, open the memory, the descriptor and the log."""
        self.parser.setup()
        self.replies.setup()
        if self._memory is None and self.memory_path is not None:
            self._memory = open_memory(self.memory_path, self.config)
        self.describer.setup()
        self._refresh_known()
        self._conversation = Conversation(
            self.memory, self.replies, self.parser, self.settings, memory_distance(self.config)
        )
        self._turns = TurnTaker(self._conversation, self.window, self._describe_all)
        if self.log_path is not None:
            self._log = SessionLog(self.log_path)
            self._log.write_header(self.config, self.memory_path)  # type: ignore[arg-type]
        return self

    def close(self) -> None:
        """Close the log, the cache, the camera models and the memory (already on disk)."""
        for perceiver in (self._perceiver, *self._streams.values()):
            if perceiver is not None:
                perceiver.close()
        self._perceiver = None
        self._streams.clear()
        self._stream_times.clear()
        if self._log is not None:
            self._log.close()
            self._log = None
        self.describer.close()
        if self._owns_memory and self._memory is not None:
            close = getattr(self._memory, "close", None)
            if close is not None:
                close()
            self._memory = None
        self._conversation = None
        self._turns = None

    def __enter__(self) -> Agent:
        return self.setup()

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def conversation(self) -> Conversation:
        if self._conversation is None:
            raise AgentError("Agent.setup() has not been called (or the agent is closed)")
        return self._conversation

    @property
    def turns(self) -> TurnTaker:
        """The turn-taker: pairs words with gestures (dialogue/turns.py)."""
        if self._turns is None:
            raise AgentError("Agent.setup() has not been called (or the agent is closed)")
        return self._turns

    @property
    def state(self) -> State:
        return self.conversation.state

    # -- events ---------------------------------------------------------------------------

    def hear(self, utterance: Utterance) -> TurnResult:
        """One utterance: understand it; the turn-taker pairs it with the gestures around it
        and the conversation acts."""
        turns = self.turns
        t0 = time.perf_counter()
        parse = self.parser.parse(utterance.text)
        t1 = time.perf_counter()
        outcome = turns.hear(utterance, parse)
        t2 = time.perf_counter()
        errors = ("empty utterance",) if not utterance.text.strip() else ()
        result = TurnResult(
            "utterance",
            max(utterance.end, utterance.start),
            outcome.parse or parse,
            outcome.fusion.mode if outcome.fusion is not None else None,
            outcome.decisions,
            errors + outcome.errors,
            {"parse": (t1 - t0) * 1e3, "decide": (t2 - t1) * 1e3},
        )
        self._write(utterance, result)
        return result

    def see(
        self, interaction: Interaction, describe: bool = True, speaking: bool = False
    ) -> TurnResult:
        """One detector report: describe its views, then the turn-taker decides what it is for.

        ``describe=False`` leaves the views to be described when a turn uses them (a live
        camera offers speak-only candidates in every frame; most are never talked about).
        ``speaking``: the person is talking (voice activity): the words that follow get the
        first claim on this gesture (docs/dialogue.md)."""
        turns = self.turns
        t0 = time.perf_counter()
        described, errors = self._describe(interaction) if describe else (interaction, ())
        t1 = time.perf_counter()
        outcome = turns.see(described, speaking=speaking)
        t2 = time.perf_counter()
        result = TurnResult(
            "interaction",
            interaction.time,
            decisions=outcome.decisions,
            errors=errors + outcome.errors,
            timings_ms={"describe": (t1 - t0) * 1e3, "decide": (t2 - t1) * 1e3},
            interaction=interaction.kind,
        )
        self._write(described, result)
        return result

    def see_frame(
        self,
        frame: np.ndarray,
        timestamp: float,
        source: str = "frame",
        speaking: bool = False,
        stream: str | None = None,
    ) -> TurnResult:
        """A whole camera frame: perception finds the interaction and the target, then as
        :meth:`see`. The body and hand models load on the first frame.

        ``stream`` names the camera the frame comes from (``teachbot live``, a replay): its
        frames go through that stream's own perceiver, in the models' tracking mode, with the
        gesture's persistence and the held object's hold-over reckoned in ``timestamp``'s
        seconds (docs/perception.md), so the frames must come in time order. Without it the
        frame is a still (a scenario's ``frame:``, chat's ``/frame``), decided on its own."""
        from teachbot.perception.vision.images import ImageError, check_rgb

        try:
            frame = check_rgb(frame)
        except ValueError as exc:  # a caller's frame of the wrong shape or type: input error
            raise ImageError(f"{source}: {exc}") from None
        perceiver = self._perceiver_for(stream, timestamp)
        t0 = time.perf_counter()
        perception = perceiver.process(frame, timestamp)
        event = perceiver.interaction_event(perception, frame, source)
        ms = (time.perf_counter() - t0) * 1e3
        if stream is not None:
            self._stream_times[stream] = timestamp
        describe = event.kind is not InteractionKind.SPEAK
        result = self.see(event, describe=describe, speaking=speaking)
        return replace(result, timings_ms={**result.timings_ms, "perceive": ms})

    def _perceiver_for(self, stream: str | None, timestamp: float) -> Perceiver:
        """The stills perceiver, or ``stream``'s video one (made on its first frame)."""
        from teachbot.perception.vision.images import ImageError

        if stream is None:
            if self._perceiver is None:
                self._perceiver = self._make_perceiver(video=False)
            return self._perceiver
        last = self._stream_times.get(stream)
        if last is not None and timestamp < last:
            raise ImageError(
                f"stream {stream!r}: frame time goes back from {last:.3f} to {timestamp:.3f} s"
            )
        found: Perceiver | None = self._streams.pop(stream, None)
        if found is None:
            while len(self._streams) >= MAX_STREAMS:
                oldest = next(iter(self._streams))
                self._streams.pop(oldest).close()
                self._stream_times.pop(oldest, None)
            found = self._make_perceiver(video=True)
        self._streams[stream] = found  # the most recently seen last
        return found

    def _make_perceiver(self, video: bool) -> Perceiver:
        from teachbot.perception.vision.perceiver import Perceiver

        return Perceiver(video=video, **self.config.perception.perceiver_options()).setup()

    @property
    def holding_gesture(self) -> bool:
        """A gesture waits for words that may claim it (docs/dialogue.md)."""
        return self.turns.holding

    def tick(self, now: float) -> TurnResult | None:
        """Let time pass: fires the timeouts that are due and settles the gestures no words
        can claim any more (call it from the robot's loop)."""
        return self._ticked("tick", now, self.turns.tick(now))

    def _ticked(self, event: str, now: float, outcome: TurnOutcome) -> TurnResult | None:
        if not outcome.decisions and not outcome.errors:
            return None
        result = TurnResult(event, now, decisions=outcome.decisions, errors=outcome.errors)
        self._write(None, result)
        return result

    def make_transcriber(self) -> Any:
        """A set-up :class:`~teachbot.perception.speech.StreamingTranscriber` for this agent's
        speech
        config (engine, model, trailing silence); sessions feed it audio and pass its final
        utterances to :meth:`hear`."""
        from teachbot.perception.speech import (
            PocketSphinxRecognizer,
            StreamingTranscriber,
            WhisperRecognizer,
            make_recognizer,
        )

        sc = self.config.speech
        options: dict[str, Any] = {}
        if sc.asr == "whisper":
            options = {
                "beam_size": sc.whisper_beam_size,
                "cpu_threads": sc.whisper_threads,
                "compute_type": sc.whisper_compute_type,
                "window": sc.whisper_window,
                "sha256": sc.asr_model_sha256,
                "cache": whisper_cache_dir(),
            }
        recognizer = make_recognizer(sc.asr, sc.asr_model, **options)
        if isinstance(recognizer, PocketSphinxRecognizer) and sc.second_pass != "none":
            recognizer = self._two_pass(recognizer)
        if isinstance(recognizer, WhisperRecognizer) and sc.rescore == "commands":
            recognizer.choose = self._first_command
        if isinstance(recognizer, WhisperRecognizer) and sc.bias != "none":
            bias = self._bias_text
            if sc.bias == "prompt":
                recognizer.prompt = bias
            else:
                recognizer.hotwords = bias
        return StreamingTranscriber(
            recognizer,
            trailing_silence=sc.trailing_silence,
            endpointer=sc.endpointer,
            speculate_after=min(sc.speculate_after, sc.trailing_silence / 2),
            partial_every=sc.partial_every,
        ).setup()

    def _refresh_known(self) -> None:
        """The names in memory, kept here for the recogniser's biasing: a recogniser may run on
        another thread than the one that owns the memory (``teachbot serve``), and SQLite
        connections belong to one thread."""
        self._known = tuple(self._memory.labels()) if self._memory is not None else ()

    def _bias_text(self) -> str:
        """What whisper is steered with: the names this memory knows, then the grammar's own
        words (a few teaching sentences' worth)."""
        from teachbot.dialogue.speech_grammar import bias_prompt

        known = list(self._known)
        return bias_prompt(self.parser.grammar, known)

    def _is_command(self, text: str) -> bool:
        parsed = self.parser.parse(text)
        return parsed.intent != Intent.OTHER or parsed.kind is not None

    def _first_command(self, texts: list[str]) -> int:
        """Whisper's beam re-scored against the dialogue: the first hypothesis that is a
        command ("this is a pillow" below "this is it. no."), else the best."""
        return next((k for k, text in enumerate(texts) if self._is_command(text)), 0)

    def _two_pass(self, first: Any) -> Any:
        """The open model, then the dialogue grammar with the names this memory knows."""
        from teachbot.dialogue.speech_grammar import carrier_words, dialogue_jsgf, name_candidates
        from teachbot.perception.speech import TwoPassRecognizer

        grammar = self.parser.grammar
        carrier = carrier_words(grammar)
        recognizer: TwoPassRecognizer

        def grammar_for(text: str) -> str | None:
            known = list(self._known)
            spell = recognizer.in_dictionary
            names = name_candidates(text, carrier, spell, known)
            if not names:
                return None
            return dialogue_jsgf(grammar, names, spell)

        always = self.config.speech.second_pass == "always"
        recognizer = TwoPassRecognizer(first, self._is_command, grammar_for, always=always)
        return recognizer

    def reset_conversation(self) -> None:
        """Forget the dialogue context (not the memory): a new person, a new session."""
        self.conversation.reset()
        self.turns.reset()

    # -- helpers --------------------------------------------------------------------------

    def _describe(self, interaction: Interaction) -> tuple[Interaction, tuple[str, ...]]:
        views, errors = self._describe_all(interaction.views)
        return replace(interaction, views=views), errors

    def _describe_all(
        self, views: Sequence[ObjectView]
    ) -> tuple[tuple[ObjectView, ...], tuple[str, ...]]:
        described: list[ObjectView] = []
        errors: list[str] = []
        for view in views:
            try:
                described.append(self.describe_view(view))
            except (OSError, ValueError) as exc:
                errors.append(f"{view.source}: {exc}")
        return tuple(described), tuple(errors)

    def describe_view(self, view: ObjectView) -> ObjectView:
        """The view with its descriptor (loading the image from ``view.source`` if needed)."""
        return self.describer.describe_view(view)

    def _write(self, event: Utterance | Interaction | None, result: TurnResult) -> None:
        self._refresh_known()  # every turn: a fleet replica may have learned names too
        if self._log is not None:
            self._log.write_turn(event, result.to_dict())
