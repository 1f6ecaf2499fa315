"""Parameter sets: validated on load, every value with unit and source; docs table current."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest

from model.crane import get_crane, parse_parameters
from model.errors import ParameterError
from model.parameter_spec import SPEC
from model.parameter_table import table

DOCS = Path(__file__).resolve().parents[2] / "docs" / "parameters.md"


def _raw() -> dict[str, Any]:
    return get_crane().as_json()


def test_shipped_set_is_complete_and_sourced() -> None:
    crane = get_crane()
    assert set(crane.values) == set(SPEC)
    assert all(len(src) > 3 for src in crane.sources.values())


def test_missing_value_is_named() -> None:
    raw = _raw()
    del raw["parameters"]["boom_mass_kg"]
    with pytest.raises(ParameterError, match="missing boom_mass_kg"):
        parse_parameters(raw)


def test_negative_value_is_named() -> None:
    raw = _raw()
    raw["parameters"]["carrier_mass_kg"]["value"] = -5.0
    with pytest.raises(ParameterError, match=r"carrier_mass_kg=-5.0 is outside"):
        parse_parameters(raw)


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), "12", True, None])
def test_non_numbers_are_refused(bad: object) -> None:
    raw = _raw()
    raw["parameters"]["rope_falls"]["value"] = bad
    with pytest.raises(ParameterError, match="rope_falls"):
        parse_parameters(raw)


def test_wrong_unit_is_refused() -> None:
    raw = _raw()
    raw["parameters"]["boom_length_max_m"]["unit"] = "ft"
    with pytest.raises(ParameterError, match="boom_length_max_m: unit must be 'm'"):
        parse_parameters(raw)


def test_inconsistent_values_are_named() -> None:
    with pytest.raises(ParameterError, match=r"boom_length_min_m=22\.0 must be below"):
        get_crane().with_values(boom_length_min_m=22.0)


def test_unknown_parameter_is_refused() -> None:
    raw = _raw()
    raw["parameters"]["boom_colour"] = {"value": 1.0, "unit": "1", "source": "paint"}
    with pytest.raises(ParameterError, match="unknown boom_colour"):
        parse_parameters(raw)


def test_parameter_docs_are_current() -> None:
    assert DOCS.read_text() == table(get_crane()), "run: python -m model.parameter_table"


def test_a_band_must_contain_its_value() -> None:
    raw = _raw()
    raw["parameters"]["counterweight_mass_kg"]["band"] = {
        "min": 2600.0,
        "max": 2700.0,
        "source": "a band that misses the value",
    }
    with pytest.raises(ParameterError, match="counterweight_mass_kg: band"):
        parse_parameters(raw)


def test_a_what_if_value_drops_its_band() -> None:
    crane = get_crane()
    assert "chassis_torsion_stiffness_n_m_per_rad" in crane.bands
    changed = crane.with_values(chassis_torsion_stiffness_n_m_per_rad=5e7)
    assert "chassis_torsion_stiffness_n_m_per_rad" not in changed.bands
    assert changed.bands["levelling_twist_rad"] == crane.bands["levelling_twist_rad"]


def test_a_copy_with_values_is_the_set_parsed_with_them() -> None:
    """with_values validates only what changes: the copy equals a full re-parse of the set
    with those values, and a value out of range, of the wrong type or an unknown name is
    refused as on load."""
    crane = get_crane()
    changes = {"chassis_torsion_stiffness_n_m_per_rad": 0.0, "counterweight_mass_kg": 2500}
    raw = crane.as_json()
    for key, value in changes.items():
        raw["parameters"][key]["value"] = value
        raw["parameters"][key].pop("band", None)
    assert crane.with_values(**changes) == parse_parameters(raw)
    with pytest.raises(ParameterError, match=r"counterweight_mass_kg=-1\.0 is outside"):
        crane.with_values(counterweight_mass_kg=-1.0)
    with pytest.raises(ParameterError, match="value must be finite"):
        crane.with_values(counterweight_mass_kg=math.inf)
    with pytest.raises(ParameterError, match="value must be a number"):
        crane.with_values(counterweight_mass_kg=True)
    with pytest.raises(ParameterError, match="unknown parameter 'boom_colour'"):
        crane.with_values(boom_colour=1.0)
