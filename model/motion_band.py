"""The planned motion read at every static angle around the crane, every reading simulated.

Between two motion samples (each its own max-load search) the estimate at a static angle is the
lower of (a) the lower neighbour and (b) the static hold along the path from that start times the
lower of the two neighbours' dynamic ratios (answer / static hold along its own path): (b)
follows a static trough that lies between two samples instead of jumping over it. That is an
interpolation, not evidence, and it was wrong on the unsafe side: measured against direct
max-load searches, estimates up to 3.4 % above a load a search had simulated and seen lift
(docs/capacity_around.md). So every estimate is simulated at every case of the uncertainty box
(model.search.kept_at_every_case) before it is shown, and one that breaks a limit is replaced by
a max-load search at its angle, which becomes a sample.
"""

from __future__ import annotations

from dataclasses import replace

from model.capacity_types import AngleLoad, MotionSample
from model.static_hold import static_along_path

SAMPLE = "sample"
ESTIMATE = "estimate"  # not yet simulated: never returned
CHECKED = "reading between samples, simulated at every case"
REPLACED = "a reading between samples that broke a limit when simulated"  # a sample's source


def estimated_band(
    curve: list[AngleLoad], motion: list[MotionSample], travel: float
) -> list[AngleLoad]:
    """At every static sample angle: the motion sample there, else the estimate (see above)."""
    pts = sorted(motion, key=lambda m: m.slew_start_deg)
    out = []
    for s in curve:
        exact = [m for m in pts if abs(m.slew_start_deg - s.slew_deg) < 1e-9]
        if exact:
            m = exact[0]
            out.append(AngleLoad(s.slew_deg, m.max_load_kg, m.limit, m.governing_support, SAMPLE))
            continue
        after = next((i for i, m in enumerate(pts) if m.slew_start_deg > s.slew_deg), 0)
        a, b = pts[after - 1], pts[after]
        low = a if a.max_load_kg <= b.max_load_kg else b

        def ratio(m: MotionSample) -> float:
            return m.max_load_kg / m.static_along_path_kg if m.static_along_path_kg > 0 else 0.0

        shaped = min(ratio(a), ratio(b)) * static_along_path(curve, s.slew_deg, travel)
        value = min(low.max_load_kg, shaped)
        limit = low.limit if value >= low.max_load_kg else "lift-off"
        out.append(AngleLoad(s.slew_deg, value, limit, low.governing_support, ESTIMATE))
    return out


def checked_band(
    band: list[AngleLoad], kept: dict[float, bool], motion: list[MotionSample]
) -> list[AngleLoad]:
    """The band as returned, by angle: every motion sample (``motion``, the replaced estimates'
    searches included), and each estimate that was simulated at every case and kept
    (``kept[angle]``). An estimate that broke a limit is shown by its search; one not simulated
    (no time left) is left out, never shown unsimulated."""
    out = [
        AngleLoad(m.slew_start_deg, m.max_load_kg, m.limit, m.governing_support, SAMPLE)
        for m in motion
    ]
    out += [
        replace(a, source=CHECKED) for a in band if a.source == ESTIMATE and kept.get(a.slew_deg)
    ]
    return sorted(out, key=lambda a: a.slew_deg)
