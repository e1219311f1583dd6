"""teachbot's composition layer: configuration and the CLI (the Agent and sessions come next)."""
