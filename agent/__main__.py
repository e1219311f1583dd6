"""``python -m agent`` runs the teachbot CLI."""

from agent.cli import main

raise SystemExit(main())
