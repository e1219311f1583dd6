"""The held-out teaching phrases as continuous recordings through ``teachbot replay --audio``.

    python benchmarks/speech_replay.py [--engines whisper,whisper@base,whisper+partial_every=1,
        pocketsphinx]
        [--voices ...]
        [--noise clean,white20,white10,white5,babble20,babble10,babble5] [--bias none]
        [--limit N]

Each voice (flite slt/rms/awb/kal, espeak-ng en-us) says the 48 phrases of
``benchmarks/speech_heldout.py`` (written before any tuning) one after another with
``--gap`` seconds of pause, as one WAV file; noise, when asked, is mixed over the whole
recording at the given SNR (speech power over the voiced samples): white Gaussian noise, or
babble = four LibriVox readers (``../shared/data/speech/librivox``) summed. The file goes
through the product's own path, ``teachbot replay --audio FILE --json`` with a config naming
the engine, and the session log gives each utterance's words and confidences.

Per row: acceptance (a phrase heard as exactly one utterance whose intent and label are
right), not asked back (accepted, and the doubt rule would not ask it back or to be said
again: what a person gets without an extra turn), split/merged utterances, false teaches (a
teach or correction with a wrong name that the agent's doubt rule would not ask back: the
name's probability, its words' confidences multiplied, at least
``dialogue.confirm_name_below``; with a view at hand it would be learned unchecked),
doubtful right teaches (asked back needlessly), end of speech to reply (median/p95 of the
replay's ``latency_ms``) and replay wall time / audio length (including the engine's start-
up). Prints markdown tables.
"""

from __future__ import annotations

import argparse
import functools
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from speech_heldout import HELDOUT_2, HELDOUT_PHRASES  # noqa: E402

from teachbot.dialogue.config import DialogueConfig  # noqa: E402
from teachbot.perception.events import Word  # noqa: E402
from teachbot.perception.speech import SAMPLE_RATE, name_confidence, read_audio, write_wav  # noqa: E402

VOICES = ["flite:slt", "flite:rms", "flite:awb", "flite:kal", "espeak-ng:en-us"]
#: ``piper:STYLE`` voices (the human-like Piper joe, speech_neural.py's styles) are allowed too.
LIBRIVOX = ROOT.parent.parent / "shared" / "data" / "speech" / "librivox"
if not LIBRIVOX.is_dir():
    LIBRIVOX = Path("/work/shared/data/speech/librivox")
#: The dialogue's doubt thresholds: a turn that names an object, and any other (the agent's rule).
CONFIRM_BELOW = DialogueConfig().confirm_name_below
REPEAT_BELOW = DialogueConfig().confirm_heard_below
#: The intents the dialogue's doubt rule applies to (dialogue/conversation.py's misheard_maybe).
DOUBTED = ("teach", "correct", "forget", "confirm", "deny")
SHOW = False
#: More ``speech:`` keys for every replay (``--speech "endpointer: silero"``).
EXTRA = ""


def engine_model(spec: str) -> tuple[str, str | None]:
    """``whisper@base`` -> (whisper, bundled:base); ``whisper@/a/folder`` -> (whisper, that
    folder); ``pocketsphinx`` -> (pocketsphinx, None): an engine with another model."""
    engine, _, model = spec.partition("@")
    if model and "/" not in model and not model.startswith("bundled:"):
        model = "bundled:" + model
    return engine, model or None


def speech_yaml(engine: str, model: str | None) -> str:
    """The config's ``speech:`` block naming the engine and its model."""
    return f"speech:\n  asr: {engine}\n" + (f"  asr_model: {model}\n" if model else "")


def synthesise(voice: str, text: str, out: Path) -> np.ndarray:
    engine, name = voice.split(":")
    if engine == "piper":
        return _piper().say(voice, text, out.parent)
    if engine == "flite":
        subprocess.run(["flite", "-voice", name, "-t", text, "-o", str(out)], check=True)
    else:
        subprocess.run(["espeak-ng", "-v", name, "-w", str(out), text], check=True)
    return read_audio(out)


@functools.cache
def _piper() -> Any:
    """Piper's joe voice, loaded once (speech_neural.py's styles)."""
    from speech_neural import Voices

    return Voices()


def recording(
    voice: str, phrases: list[tuple[str, str, str | None]], gap: float, tmp: Path
) -> tuple[np.ndarray, list[tuple[float, float]]]:
    """One continuous recording and each phrase's (start, end) in it."""
    parts, spans, t = [np.zeros(int(0.5 * SAMPLE_RATE), np.int16)], [], 0.5
    for i, (text, _, _) in enumerate(phrases):
        clip = synthesise(voice, text, tmp / f"p{i}.wav")
        spans.append((t, t + clip.size / SAMPLE_RATE))
        parts += [clip, np.zeros(int(gap * SAMPLE_RATE), np.int16)]
        t += clip.size / SAMPLE_RATE + gap
    return np.concatenate(parts), spans


def babble(n: int) -> np.ndarray:
    readers = [read_audio(p).astype(np.float64) for p in sorted(LIBRIVOX.glob("*.wav"))[:4]]
    if not readers:
        raise SystemExit(f"babble needs the LibriVox recordings in {LIBRIVOX}")
    out = np.zeros(n)
    for k, r in enumerate(readers):
        tiled = np.tile(r, n // r.size + 2)
        start = (k * 7919) % r.size
        out += tiled[start : start + n] / (np.std(r) + 1e-9)
    return out


def mix(audio: np.ndarray, noise: str, rng: np.random.Generator) -> np.ndarray:
    if noise == "clean":
        return audio
    kind = noise.rstrip("0123456789")
    snr = float(noise[len(kind) :])
    signal = audio.astype(np.float64)
    voiced = np.abs(signal) > 0.05 * np.abs(signal).max()
    power = np.mean(signal[voiced] ** 2)
    base = rng.normal(0, 1, signal.size) if kind == "white" else babble(signal.size)
    base *= np.sqrt(power / 10 ** (snr / 10) / np.mean(base**2))
    return np.clip(signal + base, -32768, 32767).astype(np.int16)


def replay(
    wav: Path, engine: str, bias: str, window: str, tmp: Path
) -> tuple[list[dict], list[dict], float]:
    log = tmp / "session.jsonl"
    log.unlink(missing_ok=True)
    cfg = tmp / "config.yaml"
    engine, *keys = engine.split("+")  # whisper+partial_every=1: one more speech key
    engine, model = engine_model(engine)
    speech = speech_yaml(engine, model)
    speech += "".join(f"  {key.replace('=', ': ', 1)}\n" for key in keys)
    if engine == "whisper" and bias != "-":
        speech += f"  bias: {bias}\n"
    if engine == "whisper" and window != "-":
        speech += f"  whisper_window: {window}\n"
    speech += EXTRA
    cfg.write_text(speech + f"session:\n  log: {log}\n", encoding="utf-8")
    memory = tmp / "memory.sqlite"
    memory.unlink(missing_ok=True)
    # this checkout's code (the console script runs whichever checkout was installed)
    command = [sys.executable, "-m", "teachbot", "replay", "--audio", str(wav), "--json"]
    command += ["--config", str(cfg), "--memory", str(memory)]
    t0 = time.perf_counter()
    out = subprocess.run(
        command,
        capture_output=True,
        text=True,
        cwd=ROOT,
        env={**os.environ, "OMP_NUM_THREADS": "2"},
    )
    wall = time.perf_counter() - t0
    if out.returncode != 0:
        raise SystemExit(f"replay failed: {out.stderr.strip()}")
    turns = [json.loads(line) for line in out.stdout.splitlines() if line.startswith("{")]
    records = [json.loads(line) for line in log.read_text(encoding="utf-8").splitlines()]
    utterances = [r for r in records if "utterance" in r]
    return turns, utterances, wall


@functools.cache
def _parser() -> Any:
    from teachbot.dialogue.understanding import UtteranceParser

    parser = UtteranceParser()
    parser.setup()
    return parser


def agent_heard(rec: dict) -> tuple[str | None, str | None, float]:
    """What the agent's turn-taker acts on for a logged utterance (``dialogue.hearing.rehear``:
    the fitted name score, the beam's re-ranking): intent, label, score."""
    from teachbot.dialogue.hearing import rehear
    from teachbot.perception.events import Utterance

    u = Utterance.from_dict(rec["utterance"])
    parser = _parser()
    heard = rehear(u, parser.parse(u.text), parser)
    return str(heard.parse.intent), heard.parse.label, heard.score


def how_sure(rec: dict) -> float:
    """The agent's doubt rule on a logged utterance: the name's probability (the lowest word
    when the name is not among the words)."""
    words = [Word(w["word"], w["start"], w["end"], w["conf"]) for w in rec["utterance"]["words"]]
    parse = rec.get("parse") or {}
    named = name_confidence(words, [parse.get("label"), parse.get("wrong_label")])
    return named if named is not None else min((w.conf for w in words), default=1.0)


def score(
    phrases: list[tuple[str, str, str | None]],
    spans: list[tuple[float, float]],
    utterances: list[dict],
) -> dict[str, float]:
    heard: list[list[dict]] = [[] for _ in phrases]
    merged = 0
    for rec in utterances:
        u = rec["utterance"]
        hits = [i for i, (a, b) in enumerate(spans) if u["start"] < b + 0.3 and u["end"] > a - 0.3]
        if len(hits) > 1:
            merged += 1
        for i in hits[:1]:
            heard[i].append(rec)
    if SHOW:
        for (text, _, _), recs in zip(phrases, heard, strict=True):
            got = [(r["utterance"]["text"], (r.get("parse") or {}).get("label")) for r in recs]
            print(f"    {text!r} -> {got}", file=sys.stderr)
    accepted = unasked = split = false_teach = needless_ask = doubted_wrong = 0
    for (_, intent, label), recs in zip(phrases, heard, strict=True):
        if len(recs) > 1:
            split += 1
        if len(recs) != 1:
            continue
        got_intent, got_label, conf = agent_heard(recs[0])
        right = got_intent == intent and got_label == label
        accepted += right
        asked = got_intent in DOUBTED and conf < (CONFIRM_BELOW if got_label else REPEAT_BELOW)
        unasked += right and not asked
        if got_intent in ("teach", "correct") and got_label:
            if got_label != label:
                if conf >= CONFIRM_BELOW:
                    false_teach += 1
                else:
                    doubted_wrong += 1
            elif conf < CONFIRM_BELOW:
                needless_ask += 1
    return {
        "acceptance": accepted / len(phrases),
        "unasked": unasked / len(phrases),
        "split": split,
        "merged": merged,
        "false_teach": false_teach,
        "doubted_wrong": doubted_wrong,
        "needless_ask": needless_ask,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--engines", default="whisper,pocketsphinx")
    ap.add_argument("--voices", default=",".join(VOICES))
    ap.add_argument("--noise", default="clean")
    ap.add_argument("--bias", default="-", help="whisper: none,prompt,hotwords; -: the config's")
    ap.add_argument(
        "--window", default="-", help="whisper: encoder seconds, 0 = 30 s; -: the config's"
    )
    ap.add_argument("--speech", default="", help="more speech: keys, 'key: value; key: value'")
    ap.add_argument("--dump", type=Path, help="write every phrase's utterance records (JSON)")
    ap.add_argument("--gap", type=float, default=1.2)
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument(
        "--set",
        default="held",
        choices=("held", "held2", "dev", "neural"),
        help="held: HELDOUT_PHRASES, held2: HELDOUT_2, dev: speech_phrases.py's sets, "
        "neural: speech_neural_phrases.py's NEURAL_HELDOUT",
    )
    ap.add_argument("--show", action="store_true", help="each phrase and what was heard")
    args = ap.parse_args()
    global SHOW, EXTRA
    SHOW = args.show
    EXTRA = "".join(f"  {kv.strip()}\n" for kv in args.speech.split(";") if kv.strip())
    if args.set == "dev":
        from speech_phrases import HELDOUT, PHRASES

        phrases = (PHRASES + HELDOUT)[: args.limit or None]
    elif args.set == "neural":
        from speech_neural_phrases import NEURAL_HELDOUT

        phrases = NEURAL_HELDOUT[: args.limit or None]
    else:
        phrases = (HELDOUT_2 if args.set == "held2" else HELDOUT_PHRASES)[: args.limit or None]
    dump: list[dict] = []
    print(
        "| engine | bias | voice | noise | acceptance | not asked back | split | merged | "
        "false teaches | "
        "wrong, asked back | right, asked back | latency median ms | p95 ms | replay/audio |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    summary: dict[tuple[str, str, str], list[dict[str, float]]] = {}
    with tempfile.TemporaryDirectory() as name:
        tmp = Path(name)
        for voice in args.voices.split(","):
            audio, spans = recording(voice, phrases, args.gap, tmp)
            for noise in args.noise.split(","):
                wav = write_wav(tmp / "session.wav", mix(audio, noise, np.random.default_rng(0)))
                for engine in args.engines.split(","):
                    variants = (
                        [(b, w) for b in args.bias.split(",") for w in args.window.split(",")]
                        if engine.startswith("whisper")
                        else [("-", "-")]
                    )
                    for bias, window in variants:
                        turns, utterances, wall = replay(wav, engine, bias, window, tmp)
                        row = score(phrases, spans, utterances)
                        dump.append(
                            {
                                "engine": engine,
                                "bias": bias,
                                "window": window,
                                "voice": voice,
                                "noise": noise,
                                "phrases": phrases,
                                "spans": spans,
                                "utterances": utterances,
                            }
                        )
                        lat = [t["latency_ms"] for t in turns if t.get("latency_ms") is not None]
                        row["median"] = float(np.median(lat)) if lat else float("nan")
                        row["p95"] = float(np.percentile(lat, 95)) if lat else float("nan")
                        row["rtf"] = wall / (audio.size / SAMPLE_RATE)
                        tag = engine if window == "-" else f"{engine} w{window}"
                        summary.setdefault((tag, bias, noise), []).append(row)
                        print(
                            f"| {tag} | {bias} | {voice} | {noise} | {row['acceptance']:.2f} "
                            f"| {row['unasked']:.2f} | {row['split']} | {row['merged']} | "
                            f"{row['false_teach']} | "
                            f"{row['doubted_wrong']} | {row['needless_ask']} | "
                            f"{row['median']:.0f} | {row['p95']:.0f} | {row['rtf']:.2f} |",
                            flush=True,
                        )
    if args.dump:
        args.dump.write_text(json.dumps(dump), encoding="utf-8")
    print()
    print(
        "| engine | bias | noise | acceptance (all voices) | weakest voice | not asked back | "
        "false teaches | split+merged | latency median ms | p95 ms | replay/audio |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for (engine, bias, noise), rows in summary.items():
        acc = [r["acceptance"] for r in rows]
        print(
            f"| {engine} | {bias} | {noise} | {np.mean(acc):.2f} | {min(acc):.2f} | "
            f"{np.mean([r['unasked'] for r in rows]):.2f} | "
            f"{sum(r['false_teach'] for r in rows):.0f} | "
            f"{sum(r['split'] + r['merged'] for r in rows):.0f} | "
            f"{np.median([r['median'] for r in rows]):.0f} | "
            f"{np.median([r['p95'] for r in rows]):.0f} | "
            f"{np.median([r['rtf'] for r in rows]):.2f} |"
        )


if __name__ == "__main__":
    main()
