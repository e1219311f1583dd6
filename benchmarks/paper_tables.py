"""docs/results.md's evaluation tables: every dataset x descriptor, the cap sweep, the ablation.

Runs ``teachbot eval`` (the same code path) on the real sets in ../shared/data, writes each
report to results/eval/*.json and prints the markdown tables docs/results.md quotes.

    python benchmarks/paper_tables.py                      # everything (CNN features cached)
    python benchmarks/paper_tables.py --datasets coil100 --descriptors hcrgb
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from agent.paths import descriptor_cache_path
from agent.views import ViewDescriber
from memory.evaluation.dataset import load_manifest
from memory.evaluation.report import EvalSettings, evaluate
from memory.learners import LEARNERS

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
    args = parser.parse_args()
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
