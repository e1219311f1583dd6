"""View descriptors: colour histograms, EfficientNet-Lite0 features, their fusion, and a cache.

Every engine turns an HxWx3 uint8 RGB patch (and an optional foreground mask) into a finite
float32 vector of fixed length, so the object memory can compare views without knowing how
they were described. torch is imported only when a CNN engine is set up: the histogram
engines must work on a robot that has no torch.
"""

from __future__ import annotations

from teachbot.common import TeachbotError
from teachbot.perception.descriptors.base import DESCRIPTOR_NAMES, Descriptor, validate_vector

__all__ = [
    "DESCRIPTOR_NAMES",
    "Descriptor",
    "DescriptorError",
    "make_descriptor",
    "validate_vector",
]


class DescriptorError(TeachbotError, ValueError):
    """An unknown descriptor name."""


def make_descriptor(name: str) -> Descriptor:
    """An engine with default parameters, by the name a config file or CLI uses.

    The engine modules (and OpenCV) are imported here, so that importing this package, as the
    config does for :data:`DESCRIPTOR_NAMES`, stays light."""
    if name in ("hcrgb", "hsv"):
        from teachbot.perception.descriptors.histograms import HCRGBDescriptor, HSVDescriptor

        return HCRGBDescriptor() if name == "hcrgb" else HSVDescriptor()
    if name in ("cnn", "fused"):
        from teachbot.perception.descriptors.cnn import CNNDescriptor
        from teachbot.perception.descriptors.fused import FusedDescriptor
        from teachbot.perception.descriptors.histograms import HCRGBDescriptor

        return (
            CNNDescriptor()
            if name == "cnn"
            else FusedDescriptor([HCRGBDescriptor(), CNNDescriptor()])
        )
    if name == "cnn-trunk":
        # the fine-tuned baseline's input (teachbot eval --methods offline-finetuned), not a
        # descriptor a memory keeps: not in DESCRIPTOR_NAMES
        from teachbot.perception.descriptors.finetune import CNNTrunkDescriptor

        return CNNTrunkDescriptor()
    raise DescriptorError(
        f"unknown descriptor {name!r}; choose one of {', '.join(DESCRIPTOR_NAMES)}"
    )
