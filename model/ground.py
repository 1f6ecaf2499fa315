"""Named ground classes: a compressibility (modulus of subgrade reaction) and an allowable
bearing pressure.

Allowable pressures: Queensland mobile crane code table (../shared/crane-data.md). The
compressibility is Bowles' estimate k_s ~ 40 x SF x q_a with SF = 3, i.e. 120 q_a (k_s in
kN/m^3 for q_a in kPa; Foundation Analysis and Design, section 9-6), which falls inside Bowles'
Table 9-1 ranges for the matching soils (clay 200-800 kPa: 24-48 MN/m^3).

A class is a description, not a measurement, so it stands for a range: its estimate divided and
multiplied by CLASS_RANGE_FACTOR = 2 (docs/model.md 8.2). Bowles' Table 9-1 rows for one soil
span a factor of 2 (clay below 200 kPa: 12-24; 200-800 kPa: 24-48; dense sand 64-128) to 3.3
(loose sand 4.8-16) and 8 (medium dense sand 9.6-80), and where the estimate 120 q_a falls in its
row is not known: stiff clay at 196 kPa sits on the boundary of the two clay rows, and its range
11.75-47 spans both. A class whose range leaves the model's validated range is listed but
refused where it alone would set the compressibility (give a measured value or range instead).
"""

from __future__ import annotations

from dataclasses import dataclass

from model.validated_range import COMPRESSIBILITY_MN_PER_M3

# A class's compressibility range: its estimate / 2 to x 2 (see the module text).
CLASS_RANGE_FACTOR = 2.0


@dataclass(frozen=True)
class GroundClass:
    name: str
    allowable_kpa: float
    compressibility_mn_per_m3: float  # the estimate: the class's nominal value
    source: str

    @property
    def compressibility_range_mn_per_m3(self) -> tuple[float, float]:
        """The range the class stands for, MN/m^3 (min, max)."""
        k = self.compressibility_mn_per_m3
        return (k / CLASS_RANGE_FACTOR, k * CLASS_RANGE_FACTOR)

    @property
    def may_stand_alone(self) -> bool:
        """Whether the whole range lies inside the validated range, so the class alone may set
        the compressibility."""
        lo, hi = COMPRESSIBILITY_MN_PER_M3
        c_min, c_max = self.compressibility_range_mn_per_m3
        return lo <= c_min and c_max <= hi


# Bowles: k_s ~ 40 x SF x q_a with SF = 3 (k_s in kN/m^3, q_a in kPa).
BOWLES_KS_PER_QA = 120.0


def allowable_from_compressibility_kpa(compressibility_mn_per_m3: float) -> float:
    """Allowable bearing pressure (kPa) implied by a compressibility c_p (MN/m^3): the inverse
    of the class mapping, q_a = 1000 c_p / 120 (Bowles' estimate with a safety factor of 3)."""
    return 1000.0 * compressibility_mn_per_m3 / BOWLES_KS_PER_QA


def _klass(name: str, q_a: float) -> GroundClass:
    return GroundClass(
        name,
        q_a,
        round(BOWLES_KS_PER_QA * q_a / 1000.0, 1),
        "allowable pressure: Queensland mobile crane code; k_s = 120 q_a (Bowles), "
        "the range / 2 to x 2 (Bowles' Table 9-1 rows)",
    )


GROUND_CLASSES: dict[str, GroundClass] = {
    g.name: g
    for g in [
        _klass("hard rock", 1962.0),
        _klass("shale or sandstone", 785.0),
        _klass("compacted gravel", 392.0),
        _klass("stiff clay", 196.0),
        _klass("asphalt", 196.0),
        _klass("loose sand", 98.0),
        _klass("soft clay", 98.0),
    ]
}
