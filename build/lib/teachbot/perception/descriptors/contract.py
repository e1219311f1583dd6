"""The descriptor contract, shipped with the library (like river's ``check_estimator``).

:func:`check_descriptor` runs one engine through every promise the memory relies on; each
engine in :data:`~teachbot.perception.descriptors.DESCRIPTOR_NAMES` passes it
(tests/test_contracts.py),
and a new engine of your own should too.
"""

from __future__ import annotations

import numpy as np

from teachbot.perception.descriptors.base import Descriptor

__all__ = ["ContractError", "check_descriptor", "contract_patches"]


class ContractError(AssertionError):
    """An engine broke a promise of the contract (the message says which)."""


def contract_patches(seed: int = 0) -> list[np.ndarray]:
    """Small RGB patches with distinct colour content and sizes, made from a seed."""
    rng = np.random.default_rng(seed)
    patches = []
    for h, w, colour in ((32, 32, (220, 30, 30)), (48, 24, (30, 200, 40)), (20, 60, (30, 40, 210))):
        patch = rng.integers(0, 40, size=(h, w, 3), dtype=np.uint8)
        patch[h // 4 : 3 * h // 4, w // 4 : 3 * w // 4] = colour
        patches.append(patch)
    return patches


def _require(ok: bool, message: str) -> None:
    if not ok:
        raise ContractError(message)


def check_descriptor(descriptor: Descriptor) -> None:
    """Raise :class:`ContractError` unless ``descriptor`` keeps the contract:

    - ``setup()`` may be called twice; ``dim`` is a positive int after it;
    - ``describe`` gives a finite float32 vector of length ``dim``, the same for the same input,
      different for patches of different colour;
    - ``describe_batch`` gives the rows ``describe`` gives, for patches of different sizes;
    - a full mask is accepted, and so is a partial one; an empty batch is 0 x dim;
    - bad input (float images, a wrong shape, a mask of another size) is a ``ValueError``;
    - ``config_key()`` is a non-empty string, stable between calls.
    """
    name = type(descriptor).__name__
    descriptor.setup()
    descriptor.setup()
    dim = descriptor.dim
    _require(isinstance(dim, int) and dim > 0, f"{name}.dim must be a positive int, got {dim!r}")
    patches = contract_patches()
    rows = [descriptor.describe(p) for p in patches]
    for row in rows:
        _require(isinstance(row, np.ndarray), f"{name}.describe must return an ndarray")
        _require(row.dtype == np.float32, f"{name}.describe must be float32, got {row.dtype}")
        _require(row.shape == (dim,), f"{name}.describe has shape {row.shape}, dim is {dim}")
        _require(bool(np.isfinite(row).all()), f"{name}.describe gave a non-finite value")
    again = descriptor.describe(patches[0].copy())
    _require(np.allclose(again, rows[0], atol=1e-5), f"{name}.describe is not deterministic")
    _require(
        not np.allclose(rows[0], rows[1], atol=1e-6),
        f"{name} describes a red and a green patch alike",
    )
    batch = descriptor.describe_batch(patches, [None] * len(patches))
    _require(batch.shape == (len(patches), dim), f"{name}.describe_batch has shape {batch.shape}")
    _require(
        np.allclose(batch, np.stack(rows), atol=1e-4),
        f"{name}.describe_batch rows differ from describe",
    )
    empty = descriptor.describe_batch([], [])
    _require(empty.shape == (0, dim), f"{name}.describe_batch([]) has shape {empty.shape}")
    full = np.ones(patches[0].shape[:2], dtype=bool)
    _require(descriptor.describe(patches[0], full).shape == (dim,), f"{name}: a full mask failed")
    partial = np.zeros(patches[0].shape[:2], dtype=bool)
    partial[8:24, 8:24] = True
    _require(
        bool(np.isfinite(descriptor.describe(patches[0], partial)).all()),
        f"{name}: a partial mask gave non-finite values",
    )
    bad_inputs = (
        ("a float image", patches[0].astype(np.float64), None),
        ("a 2-channel image", patches[0][:, :, :2], None),
        ("a mask of another size", patches[0], np.ones((5, 5), dtype=bool)),
    )
    for what, image, mask in bad_inputs:
        try:
            descriptor.describe(image, mask)
        except ValueError:
            continue
        raise ContractError(f"{name}.describe accepted {what}")
    key = descriptor.config_key()
    _require(isinstance(key, str) and key != "", f"{name}.config_key() must be a non-empty str")
    _require(key == descriptor.config_key(), f"{name}.config_key() is not stable")
