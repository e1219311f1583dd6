"""The input of the fine-tuned CNN baseline (``offline-finetuned``): EfficientNet-Lite0 cut
before its head.

The paper's strongest baseline fine-tunes the CNN on the taught views. On a robot's CPU the
whole network cannot be retrained per fold, so the frozen part (stem and the 16 MBConv
blocks, ImageNet weights) runs once per view, here, and its output map (320 x 7 x 7 at 224
px) is cached like any descriptor; the learner trains the part after it (the 1x1 head
convolution, from its ImageNet weights, and a new classifier) on those maps.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from teachbot.perception.descriptors.cnn import CNNDescriptor

__all__ = ["TRUNK_CHANNELS", "CNNTrunkDescriptor"]

#: Channels of EfficientNet-Lite0's last MBConv block (the head's input).
TRUNK_CHANNELS = 320


class CNNTrunkDescriptor(CNNDescriptor):
    """EfficientNet-Lite0's last MBConv block output, flattened (channels x h x w)."""

    name = "cnn-trunk"
    kind = "feature-map"

    def __init__(self, input_size: int = 224, batch_size: int = 16, threads: int | None = None):
        super().__init__(input_size, batch_size, threads)
        side = -(-input_size // 32)  # five stride-2 stages, SAME padding
        self.dim = TRUNK_CHANNELS * side * side

    def _forward(self, x: Any) -> Any:
        """The trunk's feature map: the stem and every MBConv block, no head, no pooling."""
        model = self._model
        x = model._swish(model._bn0(model._conv_stem(x)))
        for block in model._blocks:
            x = block(x, drop_connect_rate=None)
        return x

    def _finish(self, out: np.ndarray) -> np.ndarray:
        """Checked, not normalised (the fine-tuned head takes the raw map)."""
        if not np.isfinite(out).all():
            raise RuntimeError("EfficientNet-Lite0 returned a non-finite feature map")
        return out

    def config_key(self) -> str:
        return "trunk:" + super().config_key().replace("pool=avg", "cut=blocks16")

    def __repr__(self) -> str:
        return f"CNNTrunkDescriptor(input_size={self.input_size}, batch_size={self.batch_size})"
