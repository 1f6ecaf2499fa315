"""Where the confirmation (model/confirm.py) samples a band, and what its margins there say.

Pure functions of the band and of margins already simulated; nothing here simulates.
"""

from __future__ import annotations

import math

import numpy as np

from model.case_labels import BOOM_MASS, OUTRIGGER, SLEWING_DRIVE

# Values that set a mode's frequency, sampled inside their band in this many equal steps of the
# square root of the value (a frequency goes as the root of a stiffness, and as one over the root
# of a mass); the others at the middle (docs/model.md 8.2). The slewing drive's band spans a
# factor of 4 in stiffness, 2 in the slewing mode's frequency (about 1.1-2.3 Hz with 1 t at 10 m),
# and the margin dips where what a ramped stop leaves swinging peaks: the residual of a ramp of
# T s at f Hz goes as sin(pi f T) / (pi f T), so dips would repeat every 1 / T Hz, about a third
# of that wide (an explanation, not a bound). Random searches found dips 0.17-0.27 of the lowest
# frequency wide (ramps of 0.7-1.5 s): 1.6e7 to 2.35e7 N m/rad, -145.9 N at 1.875e7, between the
# end 1.5e7 and the quarter 2.625e7 (seed 231, query 15); 2.23e7 (seed 212, query 212); 2.3e7 to
# 3.4e7 (seed 211, query 684). Eighths of the frequency put a point in each of them (1.898e7,
# 2.344e7, 2.836e7, ...). The boom's mass (+-5 %) moves the boom's and the slewing inertia's
# frequencies: a band audit (seed 233, query 46) found S2 lifting in the hold at 3300-3350 kg
# (-52.9 N at 3330) while the end 3360 kg (+3.2 N), the middle 3200 kg (+653 N) and the other
# end (+1471 N) showed nothing: eighths (40 kg) put a point at 3320. The outriggers' stiffness
# (in series with the ground under each pad) moves the pads' and chassis' frequencies: a band
# audit (seed 401, query 304) found a dip at 2.1e7 N/m 0.15e7 wide (-19.1 N at a twin, +20.9 N
# at 2.05e7, +2.1 N at 2.2e7) that the middle 2.0e7 (+81.6 N) did not show: eighths put a point
# at 2.107e7.
FREQUENCY_STEPS = {SLEWING_DRIVE: 8, BOOM_MASS: 8, OUTRIGGER: 8}
# The slewing drive's dips narrow as the slew's ramps lengthen: about 1 / (3 T) Hz wide, while
# its band spans the slewing mode from f_lo to 2 f_lo (f_lo up to about 1.5 Hz), so one point per
# dip needs 3 T f_lo, about 4.5 T steps (a band audit, seed 403 query 243: ramps of 2.96 s, a dip
# from 2.40e7 to 2.80e7 N m/rad, -97 N at 2.625e7, between the eighths 2.344e7 (+121 N) and
# 2.836e7 (+22 N): 0.6 of an eighth wide).
SLEWING_STEPS_PER_RAMP_S = 4.5

# The closer look at a value found worse: CLOSER_ROUNDS rounds, each simulating the points these
# fractions of the way from the worst point to each neighbour (four points: the integrator's
# four lanes, model/parallel.py), so each round narrows the bracket around the worst by 4
CLOSER_ROUNDS = 2
CLOSER_FRACTIONS = (0.25, 0.5)


def other_ends(value: float, low: float, high: float) -> list[float]:
    """The ends of a band a value does not take: the other end, or both for a value inside the
    band (a twin's, taken from a dip: its band's ends were tried at another case and load)."""
    return [end for end in (low, high) if end != value]


def frequency_steps(name: str, slew_ramp_s: float) -> int | None:
    """The equal steps of the square root a band is sampled in (None: at its middle alone):
    FREQUENCY_STEPS', more for the slewing drive where the slew's ramps (slew_ramp_s, the
    longest, s) are long (SLEWING_STEPS_PER_RAMP_S)."""
    steps = FREQUENCY_STEPS.get(name)
    if steps is not None and name == SLEWING_DRIVE:
        steps = max(steps, math.ceil(SLEWING_STEPS_PER_RAMP_S * slew_ramp_s))
    return steps


def inside_values(name: str, low: float, high: float, slew_ramp_s: float = 0.0) -> list[float]:
    """The values inside a band the confirmation samples: frequency_steps' equal steps of the
    square root, else the middle."""
    steps = frequency_steps(name, slew_ramp_s)
    if steps is None:
        return [0.5 * (low + high)]
    root_low, root_high = math.sqrt(low), math.sqrt(high)
    return [(root_low + k / steps * (root_high - root_low)) ** 2 for k in range(1, steps)]


def nearby_values(
    name: str, value: float, low: float, high: float, slew_ramp_s: float = 0.0
) -> list[float]:
    """The values CLOSER_FRACTIONS of a sampled step (frequency_steps', else half the band)
    either side of value (in the square root), those inside the band: where a dip found at one
    load lies at another."""
    root_low, root_high = math.sqrt(low), math.sqrt(high)
    step = (root_high - root_low) / (frequency_steps(name, slew_ramp_s) or 2)
    roots = [math.sqrt(value) + s * f * step for s in (-1.0, 1.0) for f in CLOSER_FRACTIONS]
    return [r * r for r in roots if root_low <= r <= root_high]


def closer_values(points: list[tuple[float, float]]) -> list[float]:
    """One round of the closer look: the values CLOSER_FRACTIONS of the way from the worst of
    points (value, margin; ascending) to each neighbour."""
    k = min(range(len(points)), key=lambda i: points[i][1])
    return [
        points[k][0] + f * (points[j][0] - points[k][0])
        for j in (k - 1, k + 1)
        if 0 <= j < len(points)
        for f in CLOSER_FRACTIONS
    ]


def dip_edge(points: list[tuple[float, float]], kept_n: float) -> list[tuple[float, float]]:
    """The three points around an inside point that is lower than both its neighbours (a dip's
    edge: the dip lies about it, its bottom unsampled) where a dip as deep again as that point
    lies below its neighbours would come below kept_n (2 m - the lower neighbour's margin); the
    deepest such, or [] where there is none. The band audit's seed 403 query 243: eighths of
    the slewing drive's band gave +121, +22 and +157 N about 2.836e7 N m/rad, the case itself
    +8.6 N at 1.5e7; the dip's bottom, -97 N at 2.625e7, lay between the first two."""
    best: tuple[float, int] | None = None
    for k in range(1, len(points) - 1):
        m = points[k][1]
        lower = min(points[k - 1][1], points[k + 1][1])
        if math.isfinite(m) and m < lower:
            bottom = 2.0 * m - lower
            if bottom < kept_n and (best is None or bottom < best[0]):
                best = (bottom, k)
    return [] if best is None else points[best[1] - 1 : best[1] + 2]


def least_of(points: list[tuple[float, float]]) -> tuple[float, float]:
    """(value, margin) of the least of points (ascending), or of the parabola through the
    least and its neighbours where that lies between them and lower."""
    k = min(range(len(points)), key=lambda i: points[i][1])
    value, margin = points[k]
    around = points[max(0, min(k - 1, len(points) - 3)) :][:3]
    vertex = parabola_minimum(around) if len(around) == 3 else None
    if vertex is not None and vertex[1] < margin:
        value, margin = vertex
    return value, margin


def parabola_minimum(points: list[tuple[float, float]]) -> tuple[float, float] | None:
    """(x, y) of the least of the parabola through three points (x ascending or not) where it
    opens upwards and its vertex lies strictly between the outer two; None otherwise."""
    if not all(math.isfinite(y) for _, y in points):
        return None
    (x0, y0), (x1, y1), (x2, y2) = sorted(points)
    if not x0 < x1 < x2:
        return None
    a, b, c = np.polyfit([x0, x1, x2], [y0, y1, y2], 2)
    if a <= 0.0:
        return None
    x = -b / (2.0 * a)
    if not x0 < x < x2:
        return None
    return float(x), float(a * x * x + b * x + c)
