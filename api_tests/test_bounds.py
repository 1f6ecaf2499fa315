"""Every bound of a request number in the OpenAPI document is the model's (``model.bounds``).

The document is walked, so a bound written in a schema and not in the model fails here.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from app.main import create_app
from model import bounds, inputs, range_table
from model.bounds import Bound

OPERATION = {"ramp_s": bounds.RAMP_S, "start_s": bounds.START_S}
POSITION = {
    "radius_m": bounds.RADIUS_M,
    "boom_length_m": bounds.BOOM_LENGTH_M,
    "rope_length_m": bounds.ROPE_LENGTH_M,
    "slew_start_deg": bounds.SLEW_ANGLE_DEG,
}
MAX_LOAD = {**POSITION, "planned_load_kg": bounds.LOAD_KG}
EXPECTED: dict[str, dict[str, Bound]] = {
    "MaxLoadIn": MAX_LOAD,
    "CapacityAroundIn": MAX_LOAD,
    "SimulateIn": {
        **POSITION,
        "load_kg": bounds.LOAD_KG,
        "duration_s": bounds.DURATION_S,
        "sample_interval_s": bounds.SAMPLE_INTERVAL_S,
        "initial_sway_deg": bounds.SWAY_DEG,
    },
    "LoadChartIn": {
        "radii_m": bounds.RADIUS_M,
        "boom_lengths_m": bounds.BOOM_LENGTH_M,
        "rope_length_m": bounds.ROPE_LENGTH_M,
        "slew_start_deg": bounds.SLEW_ANGLE_DEG,
    },
    "SlopeIn": {"longitudinal_deg": bounds.SLOPE, "transverse_deg": bounds.SLOPE},
    "ReserveIn": {
        "force_n": bounds.RESERVE_FORCE_N,
        "fraction_of_static": bounds.RESERVE_FRACTION,
    },
    "GroundIn": {
        "compressibility_mn_per_m3": bounds.COMPRESSIBILITY,
        "mat_area_m2": bounds.MAT_AREA,
        "allowable_bearing_kpa": bounds.ALLOWABLE_KPA,
    },
    "RangeIn": {"min": bounds.COMPRESSIBILITY, "max": bounds.COMPRESSIBILITY},
    "EmergencyStopIn": {"at_s": bounds.STOP_AT_S, "ramp_s": bounds.STOP_RAMP_S},
    "SlewingOp": {
        **OPERATION,
        "angle_deg": bounds.SLEW_ANGLE_DEG,
        "speed_rad_per_s": bounds.SLEW_SPEED,
    },
    "LuffingOp": {
        **OPERATION,
        "angle_deg": bounds.LUFF_ANGLE_DEG,
        "speed_rad_per_s": bounds.LUFF_SPEED,
    },
    "HoistingOp": {
        **OPERATION,
        "distance_m": bounds.HOIST_DISTANCE_M,
        "speed_m_per_s": bounds.HOIST_SPEED,
        "slack_m": bounds.SLACK_M,
    },
    "TelescopingOp": {
        **OPERATION,
        "distance_m": bounds.TELESCOPE_DISTANCE_M,
        "speed_m_per_s": bounds.TELESCOPE_SPEED,
    },
    "DrivingOp": {
        **OPERATION,
        "distance_m": bounds.DRIVE_DISTANCE_M,
        "speed_m_per_s": bounds.TRAVEL_SPEED,
    },
}


def _numbers(schema: dict[str, Any]) -> Iterator[dict[str, Any]]:
    """Every bounded number inside a property (through unions, lists and tuples)."""
    if any(k in schema for k in ("minimum", "exclusiveMinimum", "maximum")):
        yield schema
    for key in ("anyOf", "oneOf", "prefixItems"):
        for branch in schema.get(key, []):
            yield from _numbers(branch)
    if isinstance(schema.get("items"), dict):
        yield from _numbers(schema["items"])


def test_every_request_bound_is_the_models() -> None:
    spec = create_app().openapi()["components"]["schemas"]
    seen: dict[str, dict[str, Bound]] = {}
    for name, schema in spec.items():
        if not name.endswith(("In", "Op")):  # requests only (answers carry no bounds)
            continue
        for prop, sub in schema.get("properties", {}).items():
            for number in _numbers(sub):
                bound = EXPECTED.get(name, {}).get(prop)
                assert bound is not None, f"{name}.{prop}: a bound not declared in model.bounds"
                low = "exclusiveMinimum" if bound.above else "minimum"
                assert (number[low], number["maximum"]) == bound.range, f"{name}.{prop}"
                seen.setdefault(name, {})[prop] = bound
    assert seen == EXPECTED  # every declared bound reaches the document


def test_docs_table_is_generated_from_the_bounds() -> None:
    text = (Path(__file__).resolve().parents[1] / "docs" / "architecture.md").read_text()
    start = text.index("<!-- bounds table: python -m model.bounds -->\n") + len(
        "<!-- bounds table: python -m model.bounds -->\n"
    )
    shown = text[start : text.index("\n<!-- end of bounds table -->")]
    assert shown == bounds.table(), "regenerate the table: python -m model.bounds"


def test_bound_texts() -> None:
    assert str(bounds.RADIUS_M) == "m, 2.5 to 30"
    assert bounds.RADIUS_M.span == "2.5 to 30 m"
    assert str(bounds.SLEW_SPEED) == "rad/s, > 0 and at most 1"
    assert "| `RADIUS_M` | m, 2.5 to 30 |" in bounds.table()


def _section(path: Path, start: str, end: str) -> str:
    text = path.read_text()
    return text[text.index(start) + len(start) : text.index(end)]


def test_validated_range_section_is_generated() -> None:
    """docs/model.md section 10 is ``python -m model.range_table``, from the model's numbers."""
    doc = Path(__file__).resolve().parents[1] / "docs" / "model.md"
    shown = _section(doc, "<!-- validated range: python -m model.range_table -->\n",
                     "\n<!-- end of validated range -->")  # fmt: skip
    assert shown == range_table.table(), "regenerate: python -m model.range_table"
    assert "| ramps | 0.1 to 30 s |" in shown and "|xi_9|, |xi_10| <= 25 deg" in shown


def test_the_default_rope_is_the_one_described() -> None:
    """The rope default the request describes is the one the statics uses."""
    from model.configuration import Configuration  # compiled model: fine in a test
    from model.evaluate import points
    from model.statics import solve_for_radius

    for radius_m in (5.0, 9.0, 12.0):  # the load hangs there, less the crane's elastic sag
        st = solve_for_radius(Configuration().with_(load_kg=1000.0), radius_m, 14.0)
        height_m = float(points(st.q, st.p)["load"][2])
        assert bounds.LOAD_CLEARANCE_M - 0.3 < height_m <= bounds.LOAD_CLEARANCE_M + 0.01
    assert f"{bounds.LOAD_CLEARANCE_M:g} m above the ground" in str(inputs.ROPE_LENGTH)


def test_every_answer_field_has_its_meaning_declared() -> None:
    """Each field of the model's answer types is described once (model.meanings), and the
    response schema's description is that text."""
    from app.api.schemas.answers import MaxLoadOut
    from app.api.schemas.capacity import CapacityAroundOut
    from model import capacity_types, meanings, types

    declared = {
        types.MaxLoadAnswer: meanings.MAX_LOAD,
        types.StaticLimits: meanings.STATIC_LIMITS,
        types.EnvelopeCase: meanings.ENVELOPE_CASE,
        types.CaseAnswer: meanings.CASE,
        capacity_types.AngleLoad: meanings.ANGLE_LOAD,
        capacity_types.MotionSample: meanings.MOTION_SAMPLE,
        capacity_types.CapacityAround: meanings.CAPACITY_AROUND,
    }
    internal = {"emergency_stop_s"}  # not in the response (the case's brake time is internal)
    for kind, texts in declared.items():
        names = {f.name for f in dataclasses.fields(kind)} - internal
        assert names <= set(texts), f"{kind.__name__}: no meaning for {names - set(texts)}"
    assert MaxLoadOut.model_fields["max_load_kg"].description == meanings.MAX_LOAD["max_load_kg"]
    motion = CapacityAroundOut.model_fields["motion"].description
    assert motion == meanings.CAPACITY_AROUND["motion"]


def test_an_operation_given_by_its_type_alone_is_the_models_default() -> None:
    """The operation schemas are the model's dataclasses: their defaults are the model's."""
    from typing import get_args

    from app.api.schemas.operations import SCHEMAS
    from model.operations import Operation

    for op in get_args(Operation):
        assert SCHEMAS[op.type].model_validate({"type": op.type}).model() == op()
