"""``python -m agent`` runs the teachbot CLI."""

from agent.cli import run

run()
