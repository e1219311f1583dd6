"""``teachbot eval``: the paper's protocol on a manifest dataset."""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from teachbot.agent.cli.common import UsageError, print_json
from teachbot.agent.config import TeachbotConfig
from teachbot.agent.paths import descriptor_cache_path, expand_user
from teachbot.agent.views import PATCHES, ViewDescriber, progress_bar

if TYPE_CHECKING:
    from teachbot.memory.evaluation.dataset import ManifestDataset
    from teachbot.memory.evaluation.report import EvalSettings


def _parse_cap(text: str) -> int | None:
    if text.lower() == "none":
        return None
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"cap must be a positive integer or none, got {text!r}")
    return int(text)


def _positive(text: str) -> int:
    """A count of at least 1 (``--k``, ``--n``, ``--jobs``), refused before any work starts."""
    if not text.strip().isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {text!r}")
    return int(text)


def _parse_fractions(text: str) -> tuple[float, ...]:
    try:
        values = tuple(float(part) for part in text.split(",") if part.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"fractions must be numbers, got {text!r}") from None
    if not values or any(not 0.0 < v <= 1.0 for v in values):
        raise argparse.ArgumentTypeError("fractions must be in (0, 1]")
    return values


def evaluate_dataset(
    dataset: ManifestDataset,
    settings: EvalSettings,
    describer: ViewDescriber,
    progress: bool = False,
) -> dict[str, Any]:
    """Describe the dataset's views, then run the paper's protocol on them."""
    from teachbot.memory.evaluation.report import evaluate, method_factories, method_inputs

    method_factories(settings)  # bad settings fail before the descriptors are computed
    started = time.perf_counter()
    with describer:
        features, fallbacks = describer.describe_dataset(dataset, settings.patches, progress)
    # methods that take other vectors of the same views (offline-finetuned: CNN maps)
    method_features = {}
    for method, name in method_inputs(settings).items():
        with ViewDescriber(name, describer.cache_path) as own:
            method_features[method], _ = own.describe_dataset(dataset, settings.patches, progress)
    folds = progress_bar(len({e.group for e in dataset.entries}), "folds", progress)
    try:
        return evaluate(
            dataset,
            settings,
            features,
            fallbacks,
            feature_seconds=time.perf_counter() - started,
            on_fold=lambda group: folds(1),
            method_features=method_features,
        )
    finally:
        folds(0, close=True)


def _cmd_eval(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from teachbot.memory.evaluation.dataset import load_manifest
    from teachbot.memory.evaluation.protocol import DEFAULT_FRACTIONS, plot_report
    from teachbot.memory.evaluation.report import EvalSettings, format_table
    from teachbot.memory.learners import LEARNERS

    methods = (
        tuple(m.strip() for m in args.methods.split(",") if m.strip())
        if args.methods
        else tuple(LEARNERS)
    )
    settings = EvalSettings(
        descriptor=args.descriptor,
        methods=methods,
        patches=args.patches,
        cap=args.cap,
        n=args.n,
        k=args.k,
        distance=args.distance,
        seed=args.seed,
        fractions=args.fractions or DEFAULT_FRACTIONS,
        jobs=args.jobs,
        skip_incompatible=not args.methods,
    )
    for output in (args.json, args.plot):
        if output and output != "-":
            folder = expand_user(output, "--json/--plot").resolve().parent
            if not folder.is_dir() or not os.access(folder, os.W_OK):
                raise UsageError(f"{output}: cannot write there (no such folder or no permission)")
    dataset = load_manifest(args.dataset)
    describer = ViewDescriber(
        settings.descriptor,
        None if args.no_cache or not config.descriptor.cache else descriptor_cache_path(),
    )
    report = evaluate_dataset(dataset, settings, describer, progress=not args.no_progress)
    print(format_table(report))
    if args.json:
        if args.json == "-":
            print_json(report)
        else:
            Path(args.json).write_text(json.dumps(report, indent=1) + "\n", encoding="utf-8")
    if args.plot:
        plot_report(report, args.plot)
    return 0


def register(sub: Any) -> None:
    """Add this family's sub-commands."""
    from teachbot.memory.distances import DISTANCES
    from teachbot.memory.learners import LEARNERS
    from teachbot.perception.descriptors import DESCRIPTOR_NAMES

    ev = sub.add_parser("eval", help="the paper's protocol on a manifest dataset")
    ev.add_argument("--dataset", required=True, help="folder with manifest.csv")
    ev.add_argument(
        "--descriptor", default="hcrgb", choices=DESCRIPTOR_NAMES, help="view descriptor"
    )
    ev.add_argument("--methods", help=f"comma-separated, from: {','.join(LEARNERS)} (default all)")
    ev.add_argument(
        "--patches",
        default="manual",
        choices=PATCHES,
        help="manual: the manifest's box or mask; full: the whole frame; auto: perception's own",
    )
    ev.add_argument("--cap", type=_parse_cap, default=20, help="clusters per class, or none")
    ev.add_argument("--n", type=_positive, default=3, help="merges before each replacement")
    ev.add_argument("--k", type=_positive, default=3, help="voting neighbours")
    ev.add_argument(
        "--distance",
        default="auto",
        choices=("auto", *DISTANCES),
        help="auto: Hellinger for histograms, cosine for CNN features, euclidean for fused",
    )
    ev.add_argument("--seed", type=int, default=0, help="shuffles the stream within each group")
    ev.add_argument("--fractions", type=_parse_fractions, help="e.g. 0.5,1.0 (default every 0.1)")
    ev.add_argument("--jobs", type=_positive, default=1, help="folds in parallel processes")
    ev.add_argument("--json", help="write the report here (- for stdout)")
    ev.add_argument("--plot", help="write a PNG of accuracy against stream fraction")
    ev.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    ev.add_argument("--no-cache", action="store_true", help="do not use the descriptor cache")
    ev.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    ev.set_defaults(handler=_cmd_eval)
