"""Crane parameter sets: stored as JSON data (value, unit, source), validated on load.

A set with a missing, unknown, non-finite, out-of-range or inconsistent value is refused with a
ParameterError naming the value.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

from model.errors import ParameterError

DATA_DIR = Path(__file__).resolve().parent / "data"

# name: (unit, lower bound, upper bound). Bounds are physical plausibility, not the data.
_POS = math.inf
SPEC: dict[str, tuple[str, float, float]] = {
    "outrigger_front_track_m": ("m", 1.0, 12.0),
    "outrigger_rear_track_m": ("m", 1.0, 12.0),
    "outrigger_front_distance_m": ("m", 0.3, 10.0),
    "outrigger_rear_distance_m": ("m", 0.3, 10.0),
    "outrigger_pad_diameter_m": ("m", 0.1, 2.0),
    "outrigger_stiffness_n_per_m": ("N/m", 1e5, 1e10),
    "outrigger_mass_kg": ("kg", 1.0, 5e3),
    "tyre_front_track_m": ("m", 1.0, 4.0),
    "tyre_rear_track_m": ("m", 1.0, 4.0),
    "tyre_front_distance_m": ("m", 0.3, 10.0),
    "tyre_rear_distance_m": ("m", 0.3, 10.0),
    "tyre_front_stiffness_n_per_m": ("N/m", 1e4, 1e9),
    "tyre_rear_stiffness_n_per_m": ("N/m", 1e4, 1e9),
    "tyre_front_contact_area_m2": ("m2", 1e-3, 2.0),
    "tyre_rear_contact_area_m2": ("m2", 1e-3, 2.0),
    "tyre_lateral_stiffness_n_per_m": ("N/m", 1e3, 1e9),
    "support_height_m": ("m", 0.1, 3.0),
    "slewing_ring_height_m": ("m", 0.0, 3.0),
    "boom_foot_behind_axis_m": ("m", -3.0, 3.0),
    "boom_foot_height_m": ("m", 0.0, 5.0),
    "counterweight_height_above_foot_m": ("m", -5.0, 5.0),
    "counterweight_behind_foot_m": ("m", -5.0, 10.0),
    "carrier_mass_kg": ("kg", 100.0, 2e5),
    "carrier_cg_x_m": ("m", -10.0, 10.0),
    "carrier_cg_z_m": ("m", -5.0, 5.0),
    "carrier_inertia_roll_kg_m2": ("kg m2", 1.0, 1e8),
    "carrier_inertia_pitch_kg_m2": ("kg m2", 1.0, 1e8),
    "carrier_inertia_yaw_kg_m2": ("kg m2", 1.0, 1e8),
    "front_beam_modal_mass_kg": ("kg", 1.0, 1e5),
    "rear_beam_modal_mass_kg": ("kg", 1.0, 1e5),
    "chassis_beam_modal_mass_kg": ("kg", 1.0, 1e5),
    "front_beam_stiffness_n_per_m": ("N/m", 1e4, 1e11),
    "rear_beam_stiffness_n_per_m": ("N/m", 1e4, 1e11),
    "chassis_beam_stiffness_n_per_m": ("N/m", 1e4, 1e11),
    "chassis_damping_s": ("s", 0.0, 1.0),
    "chassis_torsion_stiffness_n_m_per_rad": ("N m/rad", 0.0, 1e10),
    "levelling_twist_rad": ("rad", -0.05, 0.05),
    "superstructure_mass_kg": ("kg", 10.0, 1e5),
    "superstructure_cg_x_m": ("m", -10.0, 10.0),
    "superstructure_cg_z_m": ("m", -5.0, 5.0),
    "superstructure_inertia_x_kg_m2": ("kg m2", 1.0, 1e8),
    "superstructure_inertia_y_kg_m2": ("kg m2", 1.0, 1e8),
    "superstructure_inertia_z_kg_m2": ("kg m2", 1.0, 1e8),
    "counterweight_mass_kg": ("kg", 0.0, 1e5),
    "bearing_tilt_stiffness_n_m_per_rad": ("N m/rad", 1e5, 1e12),
    "bearing_damping_s": ("s", 0.0, 1.0),
    "boom_mass_kg": ("kg", 10.0, 1e5),
    "boom_section_mass_fraction_base": ("1", 0.2, 0.7),
    "boom_section_mass_fraction_middle": ("1", 0.1, 0.5),
    "boom_head_mass_kg": ("kg", 0.0, 1e4),
    "boom_bending_stiffness_vertical_n_m2": ("N m2", 1e5, 1e12),
    "boom_bending_stiffness_horizontal_n_m2": ("N m2", 1e5, 1e12),
    "boom_damping_s": ("s", 0.0, 1.0),
    "boom_length_min_m": ("m", 1.0, 100.0),
    "boom_length_max_m": ("m", 1.0, 100.0),
    "boom_elevation_min_deg": ("deg", -10.0, 89.0),
    "boom_elevation_max_deg": ("deg", 0.0, 89.0),
    "rope_falls": ("1", 1.0, 16.0),
    "rope_axial_stiffness_n": ("N", 1e4, 1e10),
    "rope_extra_length_m": ("m", 0.0, 50.0),
    "hook_block_mass_kg": ("kg", 0.0, 1e4),
    "winch_line_pull_n": ("N", 1e2, 1e7),
    "rated_capacity_kg": ("kg", 1.0, 1e6),
    "structural_load_moment_retracted_kg_m": ("kg m", 1e3, 1e7),
    "structural_load_moment_extended_kg_m": ("kg m", 1e3, 1e7),
    "slewing_speed_default_rad_per_s": ("rad/s", 1e-3, 1.0),
    "slewing_speed_max_rad_per_s": ("rad/s", 1e-3, 1.0),
    "slewing_ramp_default_s": ("s", 0.1, 30.0),
    "slewing_drive_stiffness_n_m_per_rad": ("N m/rad", 1e4, 1e11),
    "slewing_engine_stall_n_m": ("N m", 1.0, 1e7),  # drive_law engine (model/engine.py)
    "slewing_engine_no_load_speed_rad_per_s": ("rad/s", 1e-3, 1.0),
    "slewing_engine_friction_n_m": ("N m", 0.0, 1e7),
    "slewing_engine_startup_s": ("s", 0.0, 30.0),
    "luffing_speed_default_rad_per_s": ("rad/s", 1e-3, 1.0),
    "luffing_speed_max_rad_per_s": ("rad/s", 1e-3, 1.0),
    "luffing_ramp_default_s": ("s", 0.1, 30.0),
    "luffing_drive_stiffness_n_m_per_rad": ("N m/rad", 1e4, 1e11),
    "luffing_engine_stall_n_m": ("N m", 1.0, 1e7),
    "luffing_engine_no_load_speed_rad_per_s": ("rad/s", 1e-3, 1.0),
    "luffing_engine_friction_n_m": ("N m", 0.0, 1e7),
    "luffing_engine_startup_s": ("s", 0.0, 30.0),
    "hoisting_speed_default_m_per_s": ("m/s", 1e-3, 3.0),
    "hoisting_speed_max_m_per_s": ("m/s", 1e-3, 3.0),
    "hoisting_ramp_default_s": ("s", 0.1, 30.0),
    "hoisting_engine_stall_n": ("N", 1.0, 1e7),
    "hoisting_engine_no_load_speed_m_per_s": ("m/s", 1e-3, 3.0),
    "hoisting_engine_friction_n": ("N", 0.0, 1e7),
    "hoisting_engine_startup_s": ("s", 0.0, 30.0),
    "telescoping_speed_default_m_per_s": ("m/s", 1e-3, 3.0),
    "telescoping_speed_max_m_per_s": ("m/s", 1e-3, 3.0),
    "telescoping_ramp_default_s": ("s", 0.1, 30.0),
    "telescoping_drive_stiffness_n_per_m": ("N/m", 1e4, 1e11),
    "telescoping_engine_stall_n": ("N", 1.0, 1e7),
    "telescoping_engine_no_load_speed_m_per_s": ("m/s", 1e-3, 3.0),
    "telescoping_engine_friction_n": ("N", 0.0, 1e7),
    "telescoping_engine_startup_s": ("s", 0.0, 30.0),
    "travel_speed_default_m_per_s": ("m/s", 1e-3, 10.0),
    "travel_speed_max_m_per_s": ("m/s", 1e-3, 10.0),
    "travel_ramp_default_s": ("s", 0.1, 30.0),
    "travel_drive_stiffness_n_per_m": ("N/m", 1e3, 1e10),
    "travel_engine_stall_n": ("N", 1.0, 1e7),
    "travel_engine_no_load_speed_m_per_s": ("m/s", 1e-3, 10.0),
    "travel_engine_friction_n": ("N", 0.0, 1e7),
    "travel_engine_startup_s": ("s", 0.0, 30.0),
    "outrigger_horizontal_stiffness_n_per_m": ("N/m", 1e4, 1e11),
    "drive_damping_ratio": ("1", 0.0, 2.0),
    "ground_damping_ratio": ("1", 0.0, 2.0),
}

# (smaller, larger): the first must be strictly below the second.
_ORDERED = [
    ("boom_length_min_m", "boom_length_max_m"),
    ("boom_elevation_min_deg", "boom_elevation_max_deg"),
    ("slewing_speed_default_rad_per_s", "slewing_speed_max_rad_per_s"),
    ("luffing_speed_default_rad_per_s", "luffing_speed_max_rad_per_s"),
    ("hoisting_speed_default_m_per_s", "hoisting_speed_max_m_per_s"),
    ("telescoping_speed_default_m_per_s", "telescoping_speed_max_m_per_s"),
    ("travel_speed_default_m_per_s", "travel_speed_max_m_per_s"),
]


@dataclass(frozen=True)
class CraneParameters:
    """One validated parameter set. Values in SI units (angles as named, e.g. _deg)."""

    crane_id: str
    name: str
    version: str
    description: str
    values: Mapping[str, float]
    units: Mapping[str, str]
    sources: Mapping[str, str]
    # Documented uncertainty bands (min, max, source) of estimated values: the envelope.
    bands: Mapping[str, tuple[float, float, str]] = field(default_factory=dict)

    def __getitem__(self, name: str) -> float:
        return self.values[name]

    def with_values(self, **changes: float) -> CraneParameters:
        """A modified, re-validated copy (e.g. for tests or what-if studies)."""
        raw = self.as_json()
        for key, value in changes.items():
            if key not in raw["parameters"]:
                raise ParameterError(f"unknown parameter {key!r}")
            raw["parameters"][key]["value"] = value
            raw["parameters"][key].pop("band", None)  # a what-if value is not the estimate
        return parse_parameters(raw)

    def as_json(self) -> dict[str, Any]:
        return {
            "id": self.crane_id,
            "name": self.name,
            "version": self.version,
            "description": self.description,
            "parameters": {
                k: {"value": v, "unit": self.units[k], "source": self.sources[k]}
                | (
                    {"band": dict(zip(("min", "max", "source"), self.bands[k], strict=True))}
                    if k in self.bands
                    else {}
                )
                for k, v in self.values.items()
            },
        }


def _number(name: str, entry: Any) -> tuple[float, str, str]:
    if not isinstance(entry, dict):
        raise ParameterError(f"{name}: expected an object with value, unit and source")
    unit, low, high = SPEC[name]
    value = entry.get("value")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(f"{name}: value must be a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ParameterError(f"{name}: value must be finite, got {value!r}")
    if entry.get("unit") != unit:
        raise ParameterError(f"{name}: unit must be {unit!r}, got {entry.get('unit')!r}")
    if not low <= value <= high:
        raise ParameterError(
            f"{name}={value} is outside the plausible range [{low}, {high}] {unit}"
        )
    source = entry.get("source")
    if not isinstance(source, str) or len(source.strip()) < 3:
        raise ParameterError(f"{name}: every value needs a source or reasoning")
    return value, unit, source


def _band(name: str, entry: Mapping[str, Any], value: float) -> tuple[float, float, str] | None:
    """An optional uncertainty band {min, max, source} that must contain the value."""
    band = entry.get("band")
    if band is None:
        return None
    if not isinstance(band, dict) or set(band) != {"min", "max", "source"}:
        raise ParameterError(f"{name}: a band is an object with min, max and source")
    _, low, high = SPEC[name]
    lo, hi, source = band["min"], band["max"], band["source"]
    if not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in (lo, hi)):
        raise ParameterError(f"{name}: band min and max must be numbers")
    if not (low <= lo <= value <= hi <= high):
        raise ParameterError(
            f"{name}: band [{lo}, {hi}] must contain the value {value} and lie in [{low}, {high}]"
        )
    if not isinstance(source, str) or len(source.strip()) < 3:
        raise ParameterError(f"{name}: every band needs a source or reasoning")
    return float(lo), float(hi), source


def parse_parameters(raw: Mapping[str, Any]) -> CraneParameters:
    """Validate a parameter set given as parsed JSON."""
    for key in ("id", "name", "version", "description", "parameters"):
        if key not in raw:
            raise ParameterError(f"parameter set: missing {key!r}")
    given = raw["parameters"]
    if not isinstance(given, dict):
        raise ParameterError("parameter set: 'parameters' must be an object")
    missing = sorted(set(SPEC) - set(given))
    if missing:
        raise ParameterError(f"parameter set {raw['id']!r}: missing {', '.join(missing)}")
    unknown = sorted(set(given) - set(SPEC))
    if unknown:
        raise ParameterError(f"parameter set {raw['id']!r}: unknown {', '.join(unknown)}")
    values: dict[str, float] = {}
    units: dict[str, str] = {}
    sources: dict[str, str] = {}
    bands: dict[str, tuple[float, float, str]] = {}
    for name in SPEC:
        values[name], units[name], sources[name] = _number(name, given[name])
        band = _band(name, given[name], values[name])
        if band is not None:
            bands[name] = band
    for small, large in _ORDERED:
        if not values[small] < values[large]:
            raise ParameterError(
                f"inconsistent: {small}={values[small]} must be below {large}={values[large]}"
            )
    if values["winch_line_pull_n"] * values["rope_falls"] <= 0:
        raise ParameterError("winch_line_pull_n x rope_falls must be positive")
    return CraneParameters(
        crane_id=str(raw["id"]),
        name=str(raw["name"]),
        version=str(raw["version"]),
        description=str(raw["description"]),
        values=values,
        units=units,
        sources=sources,
        bands=bands,
    )


def load_parameter_file(path: Path) -> CraneParameters:
    try:
        raw = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise ParameterError(f"cannot read parameter set {path}: {exc}") from exc
    return parse_parameters(raw)


@cache
def catalogue() -> dict[str, CraneParameters]:
    """Every parameter set shipped in model/data, by id."""
    sets = [load_parameter_file(p) for p in sorted(DATA_DIR.glob("*.json"))]
    return {s.crane_id: s for s in sets}


DEFAULT_CRANE_ID = "ad16-class"


def get_crane(crane_id: str = DEFAULT_CRANE_ID) -> CraneParameters:
    sets = catalogue()
    if crane_id not in sets:
        raise KeyError(crane_id)
    return sets[crane_id]
