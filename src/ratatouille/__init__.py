"""Ratatouille: imitation learning for social robot navigation (see docs/architecture.md)."""

from pathlib import Path

#: The repository root (params/, models/, msg_defs/ live here): the one place it is computed.
REPO_ROOT = Path(__file__).resolve().parents[2]
