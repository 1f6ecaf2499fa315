"""The names of the banded values the envelope treats apart, and how a case's label names them.

model/envelope.py builds the cases; these are the words of their labels (read back by the
confirmations, model/twins.py, when a twin's label names a changed value once).
"""

from __future__ import annotations

from model.layout import SUPPORT_NAMES
from model.types import LiftQuery

TORSION = "chassis_torsion_stiffness_n_m_per_rad"
TWIST = "levelling_twist_rad"
OUTRIGGER = "outrigger_stiffness_n_per_m"
GRID = (TORSION, TWIST, OUTRIGGER)  # both ends (and the nominal k_tor) are cases of their own
FOR_PADS = ", masses worst for the pads"  # the label's ending of the second parameter set
DAMPING = ("drive_damping_ratio", "ground_damping_ratio", "chassis_damping_s", "boom_damping_s")
SLEWING_DRIVE = "slewing_drive_stiffness_n_m_per_rad"
# sets the boom's and the slewing inertia's frequencies (model/band_points.py)
BOOM_MASS = "boom_mass_kg"
# No static effect: first taken at the lower end (damping: no credit for it; the slewing drive:
# the end the sensitivity table, docs/sensitivity.md, shows lowers the reference answer); which
# end is worse depends on the motion (a stiffer or better damped drive passes more of a fast
# stop to the crane), so model/search.py confirms each at the governing case by simulation.
DYNAMIC_ONLY = (*DAMPING, SLEWING_DRIVE)


def near_label(support: int, bearing: bool) -> str:
    """A case label's ending for a set near the cell's worst (static_ends.NEAR_FRACTION): the
    support it is worst for."""
    name = f"S{support} ({SUPPORT_NAMES[support]})"
    return f", pad {name}{FOR_PADS}" if bearing else f", masses worst for {name} lifting"


def dynamic_ends(q: LiftQuery) -> dict[str, float]:
    """The first ends of the values with no static effect (DYNAMIC_ONLY): their lower ends."""
    bands = q.config.crane.bands
    return {name: bands[name][0] for name in DYNAMIC_ONLY if name in bands}


# How a case's label names a value with no static effect away from its first end.
DYNAMIC_WORDS = {
    "drive_damping_ratio": "drive damping {:.3g}",
    "ground_damping_ratio": "ground damping {:.3g}",
    "chassis_damping_s": "chassis damping {:.3g} s",
    "boom_damping_s": "boom damping {:.3g} s",
    SLEWING_DRIVE: "slewing drive {:.3g} N m/rad",
}
# How a case's label names each value it names (the grid's, the dynamic ones'; any other by
# its parameter name)
LABEL_WORDS = {
    TORSION: "k_tor {:.3g} N m/rad",
    TWIST: "twist {:+.1e} rad",
    OUTRIGGER: "outrigger {:.3g} N/m",
    **DYNAMIC_WORDS,
}


def _label_template(name: str) -> str:
    """The words a case's label names this parameter's value with (LABEL_WORDS, else 'name
    value'), its value as a format field."""
    return LABEL_WORDS.get(name, name + " {:.4g}")


def label_words(name: str, value: float) -> str:
    """How a case's label names a parameter's value."""
    return _label_template(name).format(value)


def names_value(part: str, name: str) -> bool:
    """Whether a part of a case's label (between commas) names this parameter's value."""
    return part.startswith(_label_template(name).split("{")[0])


def dynamic_label(q: LiftQuery, dynamic: dict[str, float]) -> str:
    """A case label's ending naming the values with no static effect not at their first ends."""
    first = dynamic_ends(q)
    moved = [
        label_words(name, value) for name, value in dynamic.items() if first.get(name) != value
    ]
    return (", " + ", ".join(moved)) if moved else ""


__all__ = [
    "BOOM_MASS",
    "DAMPING",
    "DYNAMIC_ONLY",
    "FOR_PADS",
    "GRID",
    "OUTRIGGER",
    "SLEWING_DRIVE",
    "TORSION",
    "TWIST",
    "dynamic_ends",
    "dynamic_label",
    "label_words",
    "names_value",
    "near_label",
]
