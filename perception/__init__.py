"""Perception: images and view descriptors (body, hands, gestures and speech come next)."""
