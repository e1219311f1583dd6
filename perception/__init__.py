"""Perception: images, descriptors (and later body, hands, interaction type, target patches, speech)."""
