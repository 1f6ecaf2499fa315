"""Time-history plots (PNG or SVG) with matplotlib's Agg backend, in a compute worker.

One panel per unit (support forces in kN, deflections in m, angles in rad, ...), a shared time
axis, and a marker where the simulation ended at a lift-off.
"""

from __future__ import annotations

import io
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

MEDIA_TYPES = {"png": "image/png", "svg": "image/svg+xml"}


@dataclass(frozen=True)
class Line:
    label: str
    unit: str
    values: np.ndarray


def render(
    time_s: np.ndarray,
    lines: list[Line],
    title: str,
    image_format: str,
    note: tuple[float, str] | None = None,
) -> bytes:
    """The figure as PNG or SVG bytes. ``note``: (time, text) of a vertical marker."""
    _config_dir()
    import matplotlib

    matplotlib.use("Agg", force=True)
    from matplotlib.figure import Figure  # no pyplot: no global state, no GUI

    units = list(dict.fromkeys(line.unit for line in lines))
    fig = Figure(figsize=(9.0, 2.2 + 2.3 * len(units)), dpi=100, layout="constrained")
    axes = fig.subplots(len(units), 1, sharex=True, squeeze=False)[:, 0]
    for ax, unit in zip(axes, units, strict=True):
        for line in (x for x in lines if x.unit == unit):
            ax.plot(time_s, line.values, label=line.label, linewidth=1.2)
        ax.set_ylabel(unit)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
        if note is not None:
            ax.axvline(note[0], color="red", linestyle="--", linewidth=1.0)
    axes[-1].set_xlabel("time (s)")
    if note is not None:
        axes[0].annotate(
            note[1], (note[0], 1.0), xycoords=("data", "axes fraction"), color="red",
            ha="right", va="bottom", fontsize="small",
        )  # fmt: skip
    fig.suptitle(title, fontsize="medium")
    buffer = io.BytesIO()
    metadata = {"Date": None} if image_format == "svg" else {}
    fig.savefig(buffer, format=image_format, metadata=metadata)
    return buffer.getvalue()


def _config_dir() -> None:
    """A writable matplotlib cache for users without a writable home (the container's)."""
    if "MPLCONFIGDIR" not in os.environ and not os.access(Path.home(), os.W_OK):
        path = Path(tempfile.gettempdir()) / f"crane-matplotlib-{os.getuid()}"
        path.mkdir(mode=0o700, exist_ok=True)
        os.environ["MPLCONFIGDIR"] = str(path)
