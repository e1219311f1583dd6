"""How well the calibrated open-set threshold separates known objects from new ones.

On a manifest dataset: a random fifth of the objects are never taught; the memory learns
the other objects from every group but one; then the held-out group's views are asked.
Reported: the share of views of known objects answered (not "unknown") and correct, and
the share of views of never-taught objects answered "unknown".

    python benchmarks/open_set.py --dataset ../shared/data/coil100 --descriptor hcrgb
"""

from __future__ import annotations

import argparse

import numpy as np

from agent.paths import descriptor_cache_path
from agent.views import ViewDescriber
from memory import make_learner
from memory.distances import auto_distance
from memory.evaluation.dataset import load_manifest


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dataset", required=True)
    parser.add_argument("--descriptor", default="hcrgb")
    parser.add_argument("--learner", default="incremental")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    data = load_manifest(args.dataset)
    with ViewDescriber(args.descriptor, descriptor_cache_path()) as describer:
        features, _ = describer.describe_dataset(data, "manual")
    labels = np.array([e.label for e in data.entries])
    groups = np.array([e.group for e in data.entries])
    rng = np.random.default_rng(args.seed)
    objects = sorted(set(labels))
    novel = set(rng.choice(objects, size=max(1, len(objects) // 5), replace=False).tolist())
    print(
        f"{data.name} / {args.descriptor} / {args.learner}: {len(novel)} of {len(objects)} "
        "objects never taught"
    )
    print(
        f"{'held-out group':>22} {'known: answered right':>22} {'known: unknown':>15} "
        f"{'new: unknown':>13}"
    )
    rows = []
    for held_out in sorted(set(groups)):
        memory = make_learner(args.learner, distance=auto_distance(args.descriptor))
        train = np.flatnonzero((groups != held_out) & ~np.isin(labels, list(novel)))
        for index in rng.permutation(train):
            memory.learn_one(features[index], str(labels[index]))
        test = np.flatnonzero(groups == held_out)
        known_right = known_unknown = novel_unknown = n_known = n_novel = 0
        for index in test:
            answer = memory.recognize(features[index])
            if labels[index] in novel:
                n_novel += 1
                novel_unknown += answer.unknown
            else:
                n_known += 1
                known_unknown += answer.unknown
                known_right += (not answer.unknown) and answer.label == labels[index]
        row = (known_right / n_known, known_unknown / n_known, novel_unknown / max(1, n_novel))
        rows.append(row)
        print(f"{held_out:>22} {row[0]:>22.3f} {row[1]:>15.3f} {row[2]:>13.3f}")
    mean = np.mean(rows, axis=0)
    print(f"{'mean':>22} {mean[0]:>22.3f} {mean[1]:>15.3f} {mean[2]:>13.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
