"""How well the memory's open-set rule separates known objects from never-taught ones.

On a manifest dataset: a random fifth of the objects (by ``--seed``) are never taught; for
each held-out group the memory learns the other objects from every other group (streamed
group after group, as in ``teachbot eval``), then the held-out group's views are asked.
Per row: the share of known objects' views wrongly called unknown, the share answered right,
and the share of never-taught objects' views called unknown; "far" columns count only views
beyond ``dialogue.guess_within`` (1.5) times the threshold (nearer ones the robot asks about
as a guess). ``--views N`` teaches each object only N views (the prior decides there);
``--prior DATASET`` measures the prior on another dataset instead of the shipped one. The
target (issue 15): at least 80% of new objects called unknown with at most 5% of known views
rejected.

    python benchmarks/open_set.py --datasets coil100 icub --descriptors hcrgb cnn fused
    python benchmarks/open_set.py --measure-prior      # the priors in memory.distances
    python benchmarks/open_set.py --datasets icub --prior coil100 --views 3

``--measure-prior`` measures the prior thresholds on CORe50 (other data than the test sets):
per descriptor, the 95% quantile of the distance from a view to the nearest view of the same
object in another session, times 1.25.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from teachbot.agent.paths import descriptor_cache_path
from teachbot.agent.views import ViewDescriber
from teachbot.memory import make_learner
from teachbot.memory.distances import auto_distance, pair_distances
from teachbot.memory.evaluation.dataset import load_manifest

DATA = Path(__file__).resolve().parents[2] / "shared" / "data"


def features(dataset: str, descriptor: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    data = load_manifest(DATA / dataset)
    with ViewDescriber(descriptor, descriptor_cache_path()) as describer:
        rows, _ = describer.describe_dataset(data, "manual")
    labels = np.array([e.label for e in data.entries])
    groups = np.array([e.group for e in data.entries])
    return rows, labels, groups


@dataclass(frozen=True)
class OpenSetRow:
    """The rates of one benchmark row; ``*_far`` are at ``GUESS_WITHIN`` times the threshold."""

    known_rejected: float
    known_right: float
    new_rejected: float
    known_rejected_far: float
    new_rejected_far: float
    n_novel: int


#: dialogue.guess_within's default: a view up to this many thresholds away is asked about
GUESS_WITHIN = 1.5


def open_set_row(
    dataset: str,
    descriptor: str,
    learner: str,
    seed: int,
    prior: float | str = "auto",
    views: int | None = None,
) -> OpenSetRow:
    """One row: ``prior`` is the learner's ``unknown_prior``; ``views`` teaches each object
    at most that many views per fold (few examples: the prior decides), None every view."""
    xs, labels, groups = features(dataset, descriptor)
    rng = np.random.default_rng(seed)
    objects = sorted(set(labels.tolist()))
    novel = set(rng.choice(objects, size=max(1, len(objects) // 5), replace=False).tolist())
    is_novel = np.isin(labels, sorted(novel))
    known: list[tuple[float, bool]] = []  # (distance / threshold, right label)
    new: list[float] = []
    for held_out in sorted(set(groups.tolist())):
        memory = make_learner(learner, distance=auto_distance(descriptor), unknown_prior=prior)
        taught: dict[str, int] = {}
        for group in sorted(set(groups.tolist()) - {held_out}):
            train = np.flatnonzero((groups == group) & ~is_novel)
            for index in rng.permutation(train):
                label = str(labels[index])
                if views is not None and taught.get(label, 0) >= views:
                    continue
                taught[label] = taught.get(label, 0) + 1
                memory.learn_one(xs[index], label)
        for index in np.flatnonzero(groups == held_out):
            answer = memory.recognize(xs[index])
            ratio = 0.0  # no threshold yet: nothing is called unknown
            if answer.threshold is not None:
                ratio = answer.distance / max(answer.threshold, 1e-12)
            if is_novel[index]:
                new.append(ratio)
            else:
                known.append((ratio, answer.label == labels[index]))
    ratios = np.array([r for r, _ in known])
    right = np.array([ok for _, ok in known])
    novel_ratios = np.array(new)
    return OpenSetRow(
        float(np.mean(ratios > 1.0)),
        float(np.mean((ratios <= 1.0) & right)),
        float(np.mean(novel_ratios > 1.0)) if len(new) else math.nan,
        float(np.mean(ratios > GUESS_WITHIN)),
        float(np.mean(novel_ratios > GUESS_WITHIN)) if len(new) else math.nan,
        len(novel),
    )


def measure_prior(descriptor: str, dataset: str) -> float:
    """The prior threshold for ``descriptor``'s distance, measured on ``dataset``."""
    xs, labels, groups = features(dataset, descriptor)
    dist = pair_distances(xs, auto_distance(descriptor))
    same = (labels[:, None] == labels[None, :]) & (groups[:, None] != groups[None, :])
    nearest = np.where(same, dist, np.inf).min(axis=1)
    nearest = nearest[np.isfinite(nearest)]
    return float(np.quantile(nearest, 0.95)) * 1.25


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--datasets", nargs="+", default=["coil100", "icub"])
    parser.add_argument("--descriptors", nargs="+", default=["hcrgb", "cnn", "fused"])
    parser.add_argument("--learners", nargs="+", default=["incremental-lda", "incremental"])
    parser.add_argument("--seeds", nargs="+", type=int, default=[0])
    parser.add_argument("--measure-prior", action="store_true")
    parser.add_argument("--prior-datasets", nargs="+", default=["icub", "coil100", "core50"])
    parser.add_argument(
        "--prior",
        default="shipped",
        help="shipped (memory.distances), or a dataset to measure each descriptor's prior on",
    )
    parser.add_argument("--views", type=int, help="teach at most this many views per object")
    args = parser.parse_args()
    if not DATA.is_dir():
        print(f"needs the real data in {DATA}", file=sys.stderr)
        return 2
    if args.measure_prior:
        names = args.prior_datasets
        print(f"| descriptor | distance | {' | '.join(names)} |\n|---|---|{'---|' * len(names)}")
        for descriptor in args.descriptors:
            cells = [f"{measure_prior(descriptor, name):.3f}" for name in names]
            print(
                f"| {descriptor} | {auto_distance(descriptor)} | {' | '.join(cells)} |", flush=True
            )
        return 0
    print(
        f"prior: {args.prior}; views per object: {args.views or 'all'}; "
        f"'far' = beyond {GUESS_WITHIN} x the threshold (dialogue.guess_within)"
    )
    print(
        "| dataset | descriptor | learner | seed | new objects | known rejected "
        "| known right | new rejected | known rejected far | new rejected far | target met |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for dataset in args.datasets:
        for descriptor in args.descriptors:
            prior: float | str = "auto"  # shipped, else measured on the other dataset
            if args.prior != "shipped":
                prior = measure_prior(descriptor, args.prior)
            for learner in args.learners:
                for seed in args.seeds:
                    row = open_set_row(dataset, descriptor, learner, seed, prior, args.views)
                    met = "yes" if row.known_rejected <= 0.05 and row.new_rejected >= 0.80 else "no"
                    print(
                        f"| {dataset} | {descriptor} | {learner} | {seed} | {row.n_novel} "
                        f"| {row.known_rejected:.3f} | {row.known_right:.3f} "
                        f"| {row.new_rejected:.3f} | {row.known_rejected_far:.3f} "
                        f"| {row.new_rejected_far:.3f} | {met} |",
                        flush=True,
                    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
