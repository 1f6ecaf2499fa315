"""Crane parameter sets: stored as JSON data (value, unit, source), validated on load.

A set with a missing, unknown, non-finite, out-of-range or inconsistent value is refused with a
ParameterError naming the value.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from functools import cache
from pathlib import Path
from typing import Any

from model.errors import InputRangeError, ParameterError
from model.parameter_spec import SPEC

DATA_DIR = Path(__file__).resolve().parent / "data"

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

    def __getstate__(self) -> dict[str, Any]:
        """Pickled without what is kept for it (Configuration.parameter_vector, model.envelope)."""
        state = dict(self.__dict__)
        state.pop("_vectors", None)
        state.pop("_parameter_sets", None)  # model.envelope's statics (_kept)
        return state

    def with_values(self, **changes: float) -> CraneParameters:
        """A modified copy (e.g. for tests, what-if studies, the envelope's cases), validated
        as on load: the changed values one by one, then the rules between values (the rest
        was validated when this set was; re-parsing all of it cost 0.2-0.3 ms a copy)."""
        values, bands = dict(self.values), dict(self.bands)
        for key, value in changes.items():
            if key not in values:
                raise ParameterError(f"unknown parameter {key!r}")
            entry = {"value": value, "unit": self.units[key], "source": self.sources[key]}
            values[key] = _number(key, entry)[0]
            bands.pop(key, None)  # a what-if value is not the estimate
        _check_consistent(values)
        return replace(self, values=values, bands=bands)

    def at_band_values(
        self, values: Mapping[str, float], field: str = "parameters"
    ) -> CraneParameters:
        """This set with banded values moved within their documented bands: one case of the
        uncertainty envelope, re-run (a max-load answer's governing_case.parameters). A name
        without a band, or a value outside its band, is refused naming the field."""
        for name, value in values.items():
            if name not in self.bands:
                known = ", ".join(sorted(self.bands))
                raise InputRangeError(
                    f"{field}.{name}", value, f"a banded parameter: {known}", "no band"
                )
            lo, hi, _ = self.bands[name]
            span = 1e-9 * max(abs(lo), abs(hi))  # the answer's values, printed and read back
            if not lo - span <= value <= hi + span:
                raise InputRangeError(
                    f"{field}.{name}", value, f"{lo:g} to {hi:g} (its band)", "outside its band"
                )
        return self.with_values(**values) if values else self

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


def _check_consistent(values: Mapping[str, float]) -> None:
    """The rules between values: ordered pairs, a positive winch pull."""
    for small, large in _ORDERED:
        if not values[small] < values[large]:
            raise ParameterError(
                f"inconsistent: {small}={values[small]} must be below {large}={values[large]}"
            )
    if values["winch_line_pull_n"] * values["rope_falls"] <= 0:
        raise ParameterError("winch_line_pull_n x rope_falls must be positive")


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
    _check_consistent(values)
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
