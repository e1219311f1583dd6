"""How well the memory's open-set rule separates known objects from never-taught ones.

On a manifest dataset: a random fifth of the objects (by ``--seed``) are never taught; for
each held-out group the memory learns the other objects from every other group (streamed
group after group, as in ``teachbot eval``), then the held-out group's views are asked.
Per row: the share of known objects' views wrongly called unknown, the share answered right,
and the share of never-taught objects' views called unknown. The target (issue 15): at least
80% of new objects called unknown with at most 5% of known views rejected.

    python benchmarks/open_set.py --datasets coil100 icub --descriptors hcrgb cnn fused
    python benchmarks/open_set.py --measure-prior      # the priors in memory.distances

``--measure-prior`` measures the prior thresholds on CORe50 (other data than the test sets):
per descriptor, the 95% quantile of the distance from a view to the nearest view of the same
object in another session, times 1.25.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agent.paths import descriptor_cache_path
from agent.views import ViewDescriber
from memory import make_learner
from memory.distances import auto_distance, pair_distances
from memory.evaluation.dataset import load_manifest

DATA = Path(__file__).resolve().parents[2] / "shared" / "data"


def features(dataset: str, descriptor: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    data = load_manifest(DATA / dataset)
    with ViewDescriber(descriptor, descriptor_cache_path()) as describer:
        rows, _ = describer.describe_dataset(data, "manual")
    labels = np.array([e.label for e in data.entries])
    groups = np.array([e.group for e in data.entries])
    return rows, labels, groups


def open_set_row(
    dataset: str, descriptor: str, learner: str, seed: int
) -> tuple[float, float, float, int]:
    """(known rejected, known answered right, new rejected, number of new objects)."""
    xs, labels, groups = features(dataset, descriptor)
    rng = np.random.default_rng(seed)
    objects = sorted(set(labels.tolist()))
    novel = set(rng.choice(objects, size=max(1, len(objects) // 5), replace=False).tolist())
    is_novel = np.isin(labels, sorted(novel))
    counts = np.zeros(5)  # known, known rejected, known right, new, new rejected
    for held_out in sorted(set(groups.tolist())):
        memory = make_learner(learner, distance=auto_distance(descriptor))
        for group in sorted(set(groups.tolist()) - {held_out}):
            train = np.flatnonzero((groups == group) & ~is_novel)
            for index in rng.permutation(train):
                memory.learn_one(xs[index], str(labels[index]))
        for index in np.flatnonzero(groups == held_out):
            answer = memory.recognize(xs[index])
            if is_novel[index]:
                counts[3:] += (1, answer.unknown)
            else:
                right = (not answer.unknown) and answer.label == labels[index]
                counts[:3] += (1, answer.unknown, right)
    return (
        counts[1] / counts[0],
        counts[2] / counts[0],
        counts[4] / max(1.0, counts[3]),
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
        "| dataset | descriptor | learner | seed | new objects | known rejected "
        "| known right | new rejected | target met |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for dataset in args.datasets:
        for descriptor in args.descriptors:
            for learner in args.learners:
                for seed in args.seeds:
                    rejected, right, novel, n_novel = open_set_row(
                        dataset, descriptor, learner, seed
                    )
                    met = "yes" if rejected <= 0.05 and novel >= 0.80 else "no"
                    print(
                        f"| {dataset} | {descriptor} | {learner} | {seed} | {n_novel} "
                        f"| {rejected:.3f} | {right:.3f} | {novel:.3f} | {met} |",
                        flush=True,
                    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
