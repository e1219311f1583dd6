"""docs/results.md's evaluation tables: every dataset x descriptor, the cap sweep, the ablation.

Runs ``teachbot eval`` (the same code path) on the real sets in ../shared/data, writes each
report to results/eval/*.json and prints the markdown tables docs/results.md quotes.

    python benchmarks/paper_tables.py                      # everything (CNN features cached)
    python benchmarks/paper_tables.py --datasets coil100 --descriptors hcrgb
    python benchmarks/paper_tables.py --margins results/eval/issue15/*.json   # no new runs

``--margins`` reads saved reports (several files of one dataset, descriptor and seed are
joined, e.g. the peers' run and ours) and prints, per row, ours against the best peer at 50%
and 100% of the stream, then the spread of that margin over the seeds.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path
from typing import Any

from teachbot.agent.paths import descriptor_cache_path
from teachbot.agent.views import ViewDescriber
from teachbot.memory.evaluation.dataset import load_manifest
from teachbot.memory.evaluation.report import EvalSettings, evaluate
from teachbot.memory.learners import LEARNERS

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
OUT = ROOT / "results" / "eval"
METHOD_ORDER = tuple(LEARNERS)


def run(dataset: str, descriptor: str, patches: str, jobs: int, **kwargs: Any) -> dict[str, Any]:
    data = load_manifest(DATA / dataset)
    settings = EvalSettings(descriptor=descriptor, patches=patches, jobs=jobs, **kwargs)
    with ViewDescriber(descriptor, descriptor_cache_path()) as describer:
        features, fallbacks = describer.describe_dataset(data, patches)
    return evaluate(data, settings, features, fallbacks)


def main_table(reports: list[dict[str, Any]]) -> str:
    lines = [
        "| dataset | descriptor | " + " | ".join(METHOD_ORDER) + " |",
        "|---|---|" + "---|" * len(METHOD_ORDER),
    ]
    for report in reports:
        cells = []
        for name in METHOD_ORDER:
            result = report["methods"].get(name)
            if result is None:
                cells.append("-")
                continue
            acc = result["accuracy"]
            cells.append(f"{acc['0.5']:.3f} / {acc['1.0']:.3f}")
        lines.append(
            f"| {report['dataset']} | {report['descriptor']} | " + " | ".join(cells) + " |"
        )
    return "\n".join(lines)


def cost_table(reports: list[dict[str, Any]]) -> str:
    lines = [
        "| dataset | descriptor | method | vectors stored | max per class | learn ms "
        "| predict ms |",
        "|---|---|---|---|---|---|---|",
    ]
    for report in reports:
        for name in METHOD_ORDER:
            result = report["methods"].get(name)
            if result is not None:
                lines.append(
                    f"| {report['dataset']} | {report['descriptor']} | {name} | "
                    f"{result['stored_vectors']} | {result['max_vectors_per_class']} | "
                    f"{result['learn_ms']:.3f} | {result['predict_ms']:.3f} |"
                )
    return "\n".join(lines)


OURS = "incremental-lda"
PEERS = ("offline-knn", "offline-svm", "ncm", "slda", "offline-finetuned")
FRACTIONS = ("0.5", "1.0")


def join_reports(paths: list[Path]) -> dict[tuple[str, str, int], dict[str, Any]]:
    """(dataset, descriptor, seed) -> method -> result, over every report given."""
    rows: dict[tuple[str, str, int], dict[str, Any]] = defaultdict(dict)
    for path in paths:
        report = json.loads(path.read_text())
        key = (report["dataset"], report["descriptor"], int(report["seed"]))
        rows[key].update(report["methods"])
    return dict(rows)


def margin_table(rows: dict[tuple[str, str, int], dict[str, Any]]) -> str:
    """Ours against the best peer present, per fraction; a negative margin is a miss."""
    lines = [
        "| dataset | descriptor | seed | ours (incremental-lda) | best peer | margin | met |",
        "|---|---|---|---|---|---|---|",
    ]
    spread: dict[tuple[str, str], list[list[float]]] = defaultdict(list)
    for (dataset, descriptor, seed), methods in sorted(rows.items()):
        if OURS not in methods:
            continue
        ours = [methods[OURS]["accuracy"][f] for f in FRACTIONS]
        best, margins = [], []
        for i, fraction in enumerate(FRACTIONS):
            peers = {p: methods[p]["accuracy"][fraction] for p in PEERS if p in methods}
            name = max(peers, key=lambda p: peers[p])
            best.append(f"{name} {peers[name]:.3f}")
            margins.append(ours[i] - peers[name])
        spread[(dataset, descriptor)].append(margins)
        met = "yes" if min(margins) > 0 else "no"
        lines.append(
            f"| {dataset} | {descriptor} | {seed} | {ours[0]:.3f} / {ours[1]:.3f} | "
            f"{' / '.join(best)} | {margins[0]:+.3f} / {margins[1]:+.3f} | {met} |"
        )
    lines += [
        "",
        "| dataset | descriptor | seeds | margin@0.5 mean [min, max] "
        "| margin@1.0 mean [min, max] |",
        "|---|---|---|---|---|",
    ]
    for (dataset, descriptor), values in sorted(spread.items()):
        cells = []
        for column in zip(*values, strict=True):
            cells.append(
                f"{sum(column) / len(column):+.3f} [{min(column):+.3f}, {max(column):+.3f}]"
            )
        lines.append(f"| {dataset} | {descriptor} | {len(values)} | {' | '.join(cells)} |")
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--datasets", nargs="+", default=["coil100", "icub", "core50"])
    parser.add_argument("--descriptors", nargs="+", default=["hcrgb", "cnn", "fused"])
    parser.add_argument("--caps", nargs="+", default=["5", "10", "20", "40", "none"])
    parser.add_argument("--sweep-datasets", nargs="+", default=["coil100", "icub"])
    parser.add_argument("--sweep-descriptors", nargs="+", default=["hcrgb", "cnn"])
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--skip-sweep", action="store_true")
    parser.add_argument("--sweep-only", action="store_true")
    parser.add_argument("--margins", nargs="+", type=Path, help="saved reports to compare")
    args = parser.parse_args()
    if args.margins:
        print(margin_table(join_reports(args.margins)))
        return 0
    if not DATA.is_dir():
        print(f"needs the real data in {DATA}", file=sys.stderr)
        return 2
    OUT.mkdir(parents=True, exist_ok=True)
    reports = []
    for dataset in [] if args.sweep_only else args.datasets:
        for descriptor in args.descriptors:
            report = run(dataset, descriptor, "manual", args.jobs)
            (OUT / f"{dataset}-{descriptor}-manual.json").write_text(json.dumps(report, indent=1))
            reports.append(report)
            print(f"done {dataset} {descriptor}", file=sys.stderr, flush=True)
    if reports:
        print("## accuracy at 50% / 100% of the stream (mean over leave-one-group-out folds)\n")
        print(main_table(reports))
        print("\n## memory and time\n")
        print(cost_table(reports))
    if args.skip_sweep:
        return 0
    print("\n## cap sweep (incremental, paper schedule), accuracy at 100%\n")
    header = "| dataset | descriptor | " + " | ".join(f"cap {c}" for c in args.caps) + " |"
    print(header)
    print("|---|---|" + "---|" * len(args.caps))
    for dataset in args.sweep_datasets:
        for descriptor in args.sweep_descriptors:
            cells = []
            for cap in args.caps:
                report = run(
                    dataset,
                    descriptor,
                    "manual",
                    args.jobs,
                    methods=("incremental",),
                    cap=None if cap == "none" else int(cap),
                    fractions=(0.5, 1.0),
                )
                (OUT / f"{dataset}-{descriptor}-cap{cap}.json").write_text(json.dumps(report))
                result = report["methods"]["incremental"]
                cells.append(f"{result['accuracy']['1.0']:.3f} ({result['stored_vectors']})")
            print(f"| {dataset} | {descriptor} | " + " | ".join(cells) + " |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
