"""Understanding, old and new side by side: issue 23's targets in one table.

    python benchmarks/bench_understanding.py [--baseline REV] [--repeats 3] [--no-scenarios]

Three parsers in one run: the code of ``--baseline`` (a git revision, default the commit
before issue 23's changes; its tree is extracted with ``git archive`` into a temporary folder
and measured in a subprocess), this tree's grammar alone (``trained="none"``) and this tree's
grammar plus the trained parser (the default). For each: issue 23's phrasings (dev and
heldout halves: intent, name and kind right), its chatter lines taught (teach, correct or
verify), the older phrasing sets and chatter set (regression), parse time per utterance
(median and p95 over every text, each the median of ``repeats``), setup time, the memory the
parser adds (RSS after setup less RSS before the import), the wall time of ``python -m
teachbot parse "this is a mug"`` (median of 3), and issue 23's 30 conversations through
``python -m teachbot scenario``; the same for rounds 6 to 9 (round 8's 16 conversations
too) and round 11's dev batches. Prints markdown tables.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data"
#: The last commit before issue 23's code changes (it adds only the held-out sets).
BASELINE = "7f8cb5b"
CONVERSATIONS = DATA / "conversations_heldout"
#: Sets measured in their own columns (never in "older sets"; none is trained on).
MEASURED = ("issue23", "round6", "round7", "round8", "round9", "round10", "round11")


def _rss_mb() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def measure(trained: str, repeats: int) -> dict[str, Any]:
    """Run inside the process whose ``teachbot`` is the code to measure."""
    import yaml

    rss0 = _rss_mb()
    from teachbot.dialogue.understanding import UtteranceParser

    t0 = time.perf_counter()
    try:
        parser = UtteranceParser(trained=trained)  # type: ignore[call-arg]
    except TypeError:  # the baseline has no trained parser
        parser = UtteranceParser()
    parser.setup()
    setup_ms = (time.perf_counter() - t0) * 1e3
    rss = _rss_mb() - rss0

    def right(e: dict[str, Any]) -> bool:
        p = parser.parse(e["text"])
        return (
            str(p.intent) == e["intent"]
            and p.label == e["label"]
            and ("kind" not in e or p.kind == e["kind"])
        )

    def teaches(text: str) -> bool:
        return str(parser.parse(text).intent) in ("teach", "correct", "verify")

    out: dict[str, Any] = {"setup_ms": setup_ms, "rss_mb": rss}
    issue = yaml.safe_load((DATA / "phrasings_en_issue23.yaml").read_text("utf-8"))["phrasings"]
    for half in ("dev", "heldout"):
        entries = [e for e in issue if e["split"] == half]
        out[f"phrasings_{half}"] = (sum(right(e) for e in entries), len(entries))
    chatter = yaml.safe_load((DATA / "chatter_en_issue23.yaml").read_text("utf-8"))["chatter"]
    for half in ("dev", "heldout"):
        out[f"chatter_{half}"] = (sum(teaches(t) for t in chatter[half]), len(chatter[half]))
    for half, fname in (
        ("dev", "phrasings_en_round6_dev.yaml"),
        ("heldout", "phrasings_en_round6.yaml"),
    ):
        entries = yaml.safe_load((DATA / fname).read_text("utf-8"))["phrasings"]
        out[f"round6_{half}"] = (sum(right(e) for e in entries), len(entries))
    for half, fname in (
        ("dev", "chatter_en_round6_dev.yaml"),
        ("heldout", "chatter_en_round6.yaml"),
    ):
        lines = yaml.safe_load((DATA / fname).read_text("utf-8"))["chatter"][half]
        out[f"round6_chatter_{half}"] = (sum(teaches(t) for t in lines), len(lines))
    old_sets = [
        e
        for path in sorted(DATA.glob("phrasings_en*.yaml"))
        if not any(m in path.name for m in MEASURED)
        for e in yaml.safe_load(path.read_text("utf-8"))["phrasings"]
    ]
    out["older_sets"] = (sum(right(e) for e in old_sets), len(old_sets))
    round7 = yaml.safe_load((DATA / "phrasings_en_round7_dev.yaml").read_text("utf-8"))
    out["round7_dev"] = (sum(right(e) for e in round7["phrasings"]), len(round7["phrasings"]))
    # round 8 (written blind, session 24) and round 9's dev batches (session 24)
    round8 = yaml.safe_load((DATA / "phrasings_en_round8.yaml").read_text("utf-8"))["phrasings"]
    chatter8 = yaml.safe_load((DATA / "chatter_en_round8.yaml").read_text("utf-8"))["chatter"]
    for half in ("dev", "heldout"):
        entries = [e for e in round8 if e["split"] == half]
        out[f"round8_{half}"] = (sum(right(e) for e in entries), len(entries))
        out[f"round8_chatter_{half}"] = (
            sum(teaches(t) for t in chatter8[half]),
            len(chatter8[half]),
        )
    round9 = yaml.safe_load((DATA / "phrasings_en_round9_dev.yaml").read_text("utf-8"))["phrasings"]
    out["round9_dev"] = (sum(right(e) for e in round9), len(round9))
    chatter9 = yaml.safe_load((DATA / "chatter_en_round9_dev.yaml").read_text("utf-8"))["chatter"]
    out["round9_chatter"] = (sum(teaches(t) for t in chatter9["dev"]), len(chatter9["dev"]))

    # round 10 (written blind, session 6 of 2026-12-18): rename and undo are kinds of a parse
    def right10(e: dict[str, Any]) -> bool:
        p = parser.parse(e["text"])
        kind = p.kind if p.kind in ("rename", "undo") else None
        said = kind or str(p.intent)
        label = p.label.lower() if p.label is not None else None
        want = e["label"].lower() if e["label"] is not None else None
        return said == e["intent"] and label == want

    round10 = yaml.safe_load((DATA / "phrasings_en_round10.yaml").read_text("utf-8"))
    out["round10"] = (sum(right10(e) for e in round10["phrasings"]), len(round10["phrasings"]))
    chatter10 = yaml.safe_load((DATA / "chatter_en_round10.yaml").read_text("utf-8"))["chatter"]
    out["round10_chatter"] = (
        sum(teaches(t) for t in chatter10["heldout"]),
        len(chatter10["heldout"]),
    )
    # round 11's dev batches (session 25)
    round11 = yaml.safe_load((DATA / "phrasings_en_round11_dev.yaml").read_text("utf-8"))
    out["round11_dev"] = (sum(right(e) for e in round11["phrasings"]), len(round11["phrasings"]))
    chatter11 = yaml.safe_load((DATA / "chatter_en_round11_dev.yaml").read_text("utf-8"))
    lines11 = chatter11["chatter"]["dev"]
    out["round11_chatter"] = (sum(teaches(t) for t in lines11), len(lines11))
    # every chatter line, said with an object shown: the robot asks back "Is it really called
    # ...?" when the parse is `surprising` (session 23's outside tester: 46 of 65)
    every_chatter = [
        line
        for path in sorted(DATA.glob("chatter_en*.yaml"))
        if not any(r in path.name for r in MEASURED[3:])  # session 23's 297 lines
        for lines in [yaml.safe_load(path.read_text("utf-8"))["chatter"]]
        for line in (lines if isinstance(lines, list) else [x for v in lines.values() for x in v])
    ]
    out["chatter_asked"] = (
        sum(getattr(parser.parse(t), "surprising", None) is not None for t in every_chatter),
        len(every_chatter),
    )
    old_chatter = yaml.safe_load((DATA / "chatter_en.yaml").read_text("utf-8"))["chatter"]
    out["older_chatter"] = (sum(teaches(t) for t in old_chatter), len(old_chatter))
    out["every_chatter_taught"] = (sum(teaches(t) for t in every_chatter), len(every_chatter))
    texts = [e["text"] for e in issue + old_sets] + chatter["dev"] + chatter["heldout"]
    per_text = []
    for text in texts:
        times = []
        for _ in range(repeats):
            t = time.perf_counter()
            parser.parse(text)
            times.append((time.perf_counter() - t) * 1e3)
        per_text.append(statistics.median(times))
    per_text.sort()
    out["parse_median_ms"] = statistics.median(per_text)
    out["parse_p95_ms"] = per_text[int(0.95 * len(per_text))]
    out["n_texts"] = len(texts)
    return out


def _run(code_root: Path, trained: str, repeats: int) -> dict[str, Any]:
    """``measure`` in a fresh interpreter that imports teachbot from ``code_root``."""
    env = {**os.environ, "PYTHONPATH": str(code_root)}
    script = (
        f"import sys; sys.path.insert(0, {str(ROOT / 'benchmarks')!r}); "
        "import json, bench_understanding as b; "
        f"print(json.dumps(b.measure({trained!r}, {repeats})))"
    )
    proc = subprocess.run(
        [sys.executable, "-c", script], env=env, cwd=code_root, capture_output=True, text=True
    )
    if proc.returncode != 0:
        raise SystemExit(f"measuring {code_root} failed:\n{proc.stderr[-2000:]}")
    return dict(json.loads(proc.stdout.strip().splitlines()[-1]))


def _startup_ms(code_root: Path, extra: list[str]) -> float:
    env = {**os.environ, "PYTHONPATH": str(code_root)}
    times = []
    for _ in range(3):
        t = time.perf_counter()
        subprocess.run(
            [sys.executable, "-m", "teachbot", "parse", *extra, "this is a mug"],
            env=env,
            cwd=code_root,
            check=True,
            capture_output=True,
        )
        times.append((time.perf_counter() - t) * 1e3)
    return statistics.median(times)


def _conversations(code_root: Path) -> dict[str, tuple[int, int]]:
    env = {**os.environ, "PYTHONPATH": str(code_root)}
    out = {}
    for half in ("dev", "heldout", "round8/dev", "round8/heldout", "round10/heldout"):
        with tempfile.NamedTemporaryFile(suffix=".json") as report:
            subprocess.run(
                [sys.executable, "-m", "teachbot", "scenario", str(CONVERSATIONS / half),
                 "--json", report.name],
                env=env, cwd=code_root, capture_output=True,
            )  # fmt: skip
            data = json.loads(Path(report.name).read_text() or "{}")
        out[half] = (int(data.get("passed", 0)), int(data.get("passed", 0) + data.get("failed", 0)))
    return out


def _extract(rev: str, into: Path) -> Path:
    """The repository's tree at ``rev`` in ``into`` (the rooms linked into teachbot/ as in a
    checkout)."""
    archive = into / "tree.tar"
    with archive.open("wb") as f:
        subprocess.run(["git", "-C", str(ROOT), "archive", rev], stdout=f, check=True)
    with tarfile.open(archive) as tar:
        tar.extractall(into / "tree", filter="tar")
    return into / "tree"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", default=BASELINE, help="git revision of the old parser")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--no-scenarios", action="store_true", help="skip the 30 conversations")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        old_root = _extract(args.baseline, Path(tmp))
        rows = {
            f"baseline {args.baseline}": (old_root, "auto", []),
            "grammar alone (trained: none)": (ROOT, "none", None),
            "grammar + trained parser": (ROOT, "auto", []),
        }
        results = {}
        for name, (root, trained, startup_args) in rows.items():
            r = _run(root, trained, args.repeats)
            r["startup_ms"] = _startup_ms(root, startup_args) if startup_args is not None else None
            if not args.no_scenarios and startup_args is not None:
                r["conversations"] = _conversations(root)
            results[name] = r

    def frac(pair: tuple[int, int]) -> str:
        return f"{pair[0]}/{pair[1]} ({pair[0] / pair[1]:.3f})"

    print(f"texts timed: {next(iter(results.values()))['n_texts']}, repeats {args.repeats}")
    print(
        "| parser | phrasings dev | phrasings heldout | chatter taught dev / heldout | "
        "older sets | older chatter taught | conversations dev / heldout | parse median ms | "
        "parse p95 ms | setup ms | RSS added MB | `teachbot parse` startup ms |"
    )
    rows6 = []
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    r6 = (
        "| parser | round 6 phrasings dev | round 6 phrasings heldout | "
        "round 6 chatter taught dev / heldout | round 7 dev (session 23) | "
        "all chatter asked back |"
    )
    for name, r in results.items():
        conv = r.get("conversations")
        conv_s = "-"
        if conv:
            dev, held = conv["dev"], conv["heldout"]
            conv_s = f"{dev[0]}/{dev[1]} / {held[0]}/{held[1]}"
        start = f"{r['startup_ms']:.0f}" if r["startup_ms"] is not None else "-"
        print(
            f"| {name} | {frac(r['phrasings_dev'])} | {frac(r['phrasings_heldout'])} | "
            f"{r['chatter_dev'][0]}/{r['chatter_dev'][1]} / "
            f"{r['chatter_heldout'][0]}/{r['chatter_heldout'][1]} | {frac(r['older_sets'])} | "
            f"{r['older_chatter'][0]}/{r['older_chatter'][1]} | "
            f"{conv_s} | {r['parse_median_ms']:.3f} | "
            f"{r['parse_p95_ms']:.3f} | {r['setup_ms']:.0f} | {r['rss_mb']:.1f} | {start} |"
        )
        rows6.append(
            f"| {name} | {frac(r['round6_dev'])} | {frac(r['round6_heldout'])} | "
            f"{r['round6_chatter_dev'][0]}/{r['round6_chatter_dev'][1]} / "
            f"{r['round6_chatter_heldout'][0]}/{r['round6_chatter_heldout'][1]} | "
            f"{frac(r['round7_dev'])} | {r['chatter_asked'][0]}/{r['chatter_asked'][1]} |"
        )
    print(f"\nround 6 (session 22) and round 7 (session 23)\n{r6}\n|---|---|---|---|---|---|")
    print("\n".join(rows6))
    print(
        "\nround 8 (written blind, session 24) and round 9 (session 24's dev batches)\n"
        "| parser | round 8 phrasings dev | round 8 phrasings heldout | "
        "round 8 chatter taught dev / heldout | round 8 conversations dev / heldout | "
        "round 9 phrasings dev | round 9 chatter taught dev | all chatter taught |\n"
        "|---|---|---|---|---|---|---|---|"
    )
    for name, r in results.items():
        conv = r.get("conversations") or {}
        conv8 = "-"
        if conv:
            d8, h8 = conv["round8/dev"], conv["round8/heldout"]
            conv8 = f"{d8[0]}/{d8[1]} / {h8[0]}/{h8[1]}"
        c8d, c8h = r["round8_chatter_dev"], r["round8_chatter_heldout"]
        print(
            f"| {name} | {frac(r['round8_dev'])} | {frac(r['round8_heldout'])} | "
            f"{c8d[0]}/{c8d[1]} / {c8h[0]}/{c8h[1]} | {conv8} | {frac(r['round9_dev'])} | "
            f"{r['round9_chatter'][0]}/{r['round9_chatter'][1]} | "
            f"{r['every_chatter_taught'][0]}/{r['every_chatter_taught'][1]} |"
        )
    print(
        "\nround 10 (written blind, sixth session of 2026-12-18; all held out)\n"
        "| parser | round 10 phrasings | round 10 chatter taught | round 10 conversations |\n"
        "|---|---|---|---|"
    )
    for name, r in results.items():
        conv10 = (r.get("conversations") or {}).get("round10/heldout")
        c10 = f"{conv10[0]}/{conv10[1]}" if conv10 else "-"
        ch = r["round10_chatter"]
        print(f"| {name} | {frac(r['round10'])} | {ch[0]}/{ch[1]} | {c10} |")
    print(
        "\nround 11 (session 25's dev batches)\n"
        "| parser | round 11 phrasings dev | round 11 chatter taught dev |\n|---|---|---|"
    )
    for name, r in results.items():
        c11 = r["round11_chatter"]
        print(f"| {name} | {frac(r['round11_dev'])} | {c11[0]}/{c11[1]} |")
    model = ROOT / "dialogue" / "data" / "trained_en.json"
    size = model.stat().st_size / 1e6
    print(f"\ninstall added: {model.name} {size:.2f} MB (no new run-time package)")


if __name__ == "__main__":
    main()
