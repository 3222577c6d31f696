"""Results of the commands as files: one JSON writer that every area uses (below cli.py, which only parses)."""

from __future__ import annotations

import json
from pathlib import Path


def write_json(path, data) -> Path:
    """A command's results as indented JSON (creating the folder), for people and tools alike."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=2) + "\n")
    return path
