"""matplotlib for files, never a screen: the Agg backend (nodes and CI have no display) and one
way to finish and write a figure."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save_figure(fig, path: Path, title: str, fontsize: int = 10) -> Path:
    """Title the figure, lay it out, write it as PNG (creating the folder) and free it."""
    fig.suptitle(title, fontsize=fontsize)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path
