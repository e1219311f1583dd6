"""``python -m teachbot`` runs the teachbot CLI."""

from teachbot.agent.cli import run

run()
