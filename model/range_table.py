"""docs/model.md section 10, the validated range, as a Markdown table generated from the numbers
the model checks with (``model.bounds``, ``model.validated_range``, the crane data):
``python -m model.range_table``; ``api_tests/test_bounds.py`` checks that the section is current.
"""

from __future__ import annotations

import math

from model import bounds as b
from model.configuration import Configuration
from model.layout import BEARING, LATERAL, LENGTH, ROPE, SWAY_ACROSS, SWAY_IN_PLANE
from model.validated_range import coordinate_bounds

# Coordinates bounded alike during a simulation: (first, last) index and the unit shown.
_ALIKE = (((0, 3), "m"), ((4, 6), "m"), ((7, 8), ""), ((SWAY_IN_PLANE, SWAY_ACROSS), "deg"),
          ((BEARING, BEARING), "rad"))  # fmt: skip


def _rows() -> list[tuple[str, str]]:
    crane = Configuration().crane
    e_lo, e_hi = crane["boom_elevation_min_deg"], crane["boom_elevation_max_deg"]
    return [
        ("ground compressibility c_p, each support",
         f"{b.COMPRESSIBILITY.span} (paper 30-100; Bowles' table 5-128)"),
        ("ground slope alpha_1, alpha_2", b.SLOPE.span),
        ("mat area, each support", b.MAT_AREA.span),
        ("boom length", f"{b.BOOM_LENGTH_M.span} (the parameter set)"),
        ("boom elevation", f"{e_lo:g} to {e_hi:g} deg (the radius follows)"),
        ("load", f"0 to the rated capacity {b.LOAD_KG.hi / 1000:g} t"),
        ("speeds", "up to each drive's maximum (parameters `*_speed_max_*`)"),
        ("ramps", b.RAMP_S.span),
        ("simulated time", b.DURATION_S.span),
    ]  # fmt: skip


def _during() -> str:
    """The bounds every simulated state must keep (``coordinate_bounds``)."""
    cfg = Configuration()
    lo, hi = coordinate_bounds(cfg, 14.0)
    parts = []
    for (first, last), unit in _ALIKE:
        limit = {float(hi[i]) for i in range(first, last + 1)} | {-float(lo[first])}
        assert len(limit) == 1, f"xi_{first}..xi_{last} are not bounded alike"
        value = math.degrees(limit.pop()) if unit == "deg" else limit.pop()
        names = [f"|xi_{i}|" for i in range(first, last + 1)]
        name = f"|xi_{first}..xi_{last}|" if len(names) > 2 else ", ".join(names)
        parts.append(f"{name} <= {value:.3g}{' ' + unit if unit else ''}")
    margin_cm = (cfg.crane["boom_length_min_m"] - lo[LENGTH]) * 100
    parts += [
        f"rope {lo[ROPE]:g}-{hi[ROPE]:g} m",
        f"boom length within its range (+- {margin_cm:.3g} cm)",
        f"lateral carrier displacement <= {hi[LATERAL]:g} m",
    ]
    return ", ".join(parts)


def table() -> str:
    rows = [f"| {name} | {text} |" for name, text in _rows()]
    return "\n".join(
        ["| input | range |", "| --- | --- |", *rows, "",
         f"and during every simulation: {_during()}. Leaving it is an error, not an answer."]
    )  # fmt: skip


if __name__ == "__main__":
    print(table())
