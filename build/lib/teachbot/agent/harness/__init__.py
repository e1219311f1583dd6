"""Harnesses that drive a real Agent from a script: scenario files and the spoken demo."""
