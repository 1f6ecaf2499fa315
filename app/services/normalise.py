"""Request models -> normalised requests (plain dicts), checked against the model's range.

Normalised: every default filled in, the ground class resolved, a single compressibility
expanded to four equal values, the operation as a list. Equal requests give equal dicts, so
they share one cache entry. The checks run in the web process (they are cheap) and raise
:class:`DomainInputError` naming the request field, so a bad input is refused before any
simulation is queued.
"""

from __future__ import annotations

import re
from typing import Any

from app.api.schemas.inputs import CommonIn, LoadChartIn, MaxLoadIn, SimulateIn
from app.core.domain import DomainInputError
from app.services import model_bridge as mb

_PER_SUPPORT = re.compile(r"ground\.compressibility_mn_per_m3\[(\d)\]")


def _ops(body: CommonIn) -> list[dict[str, Any]]:
    given = body.operation if isinstance(body.operation, list) else [body.operation]
    return [op.model_dump() for op in given]


def common(body: CommonIn) -> dict[str, Any]:
    g = body.ground
    allowable: float | None = None
    class_value: float | None = None
    if g.ground_class is not None:
        class_value, allowable = mb.ground_class(g.ground_class)
    if isinstance(g.compressibility_mn_per_m3, list):
        compressibility = [float(v) for v in g.compressibility_mn_per_m3]
    elif g.compressibility_mn_per_m3 is not None:
        compressibility = [float(g.compressibility_mn_per_m3)] * 4
    else:  # the schema guarantees a class when no compressibility is given
        assert class_value is not None
        compressibility = [class_value] * 4
    return {
        "crane": body.crane,
        "model": body.model,
        "support": body.support,
        "ground": {
            "compressibility_mn_per_m3": compressibility,
            "ground_class": g.ground_class,
            "allowable_kpa": allowable,
        },
        "slope": body.slope.model_dump(),
        "reserve": body.reserve.model_dump(),
        "operations": _ops(body),
        "slew_start_deg": body.slew_start_deg,
        "rope_length_m": body.rope_length_m,
    }


def max_load(body: MaxLoadIn) -> dict[str, Any]:
    norm = {**common(body), "radius_m": body.radius_m, "boom_length_m": body.boom_length_m}
    check(norm, body, [(body.boom_length_m, "body.boom_length_m")])
    return norm


def simulation(body: SimulateIn) -> dict[str, Any]:
    norm = {
        **common(body),
        "radius_m": body.radius_m,
        "boom_length_m": body.boom_length_m,
        "load_kg": body.load_kg,
        "duration_s": body.duration_s,
        "initial_sway_deg": list(body.initial_sway_deg),
        "sample_interval_s": body.sample_interval_s,
    }
    check(norm, body, [(body.boom_length_m, "body.boom_length_m")])
    if body.duration_s is not None:
        samples = int(body.duration_s / body.sample_interval_s) + 1
        if samples > mb.MAX_SAMPLES:
            raise DomainInputError(
                "body.sample_interval_s",
                body.sample_interval_s,
                f">= {body.duration_s / (mb.MAX_SAMPLES - 1):.4g} s for duration_s = "
                f"{body.duration_s:g} s",
                f"{samples} samples requested; at most {mb.MAX_SAMPLES} are returned",
            )
    return norm


def chart(body: LoadChartIn) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """(the chart's common inputs, one max-load request per cell, row-major by boom length)."""
    norm = {**common(body), "radii_m": body.radii_m, "boom_lengths_m": body.boom_lengths_m}
    booms = [(b, f"body.boom_lengths_m.{j}") for j, b in enumerate(body.boom_lengths_m)]
    check(norm, body, booms)
    base = {k: v for k, v in norm.items() if k not in ("radii_m", "boom_lengths_m")}
    cells = [
        {**base, "radius_m": r, "boom_length_m": b}
        for b in body.boom_lengths_m
        for r in body.radii_m
    ]
    return norm, cells


def check(norm: dict[str, Any], body: CommonIn, booms: list[tuple[float, str]]) -> None:
    """Refuse what the model would refuse, naming the request field."""
    lo = mb.crane_value(body.crane, "boom_length_min_m")
    hi = mb.crane_value(body.crane, "boom_length_max_m")
    for value, field in booms:
        if not lo <= value <= hi:
            raise DomainInputError(
                field, value, f"{lo:g} to {hi:g} m", f"boom length outside {body.crane}'s range"
            )
    single = not isinstance(body.operation, list)
    for index, op in enumerate(norm["operations"]):
        if op["type"] == "driving" and body.support != "tyres":
            raise DomainInputError(
                _op_field(single, index, "type"),
                "driving",
                "support = 'tyres' (or another operation type)",
                "driving is only possible on tyres: the crane cannot drive on its outriggers",
            )
    problem = mb.input_problem(norm)
    if problem is not None:
        raise DomainInputError(
            _request_field(problem, body, single),
            problem.value,
            problem.allowed,
            problem.message,
        )


def _op_field(single: bool, index: int, name: str) -> str:
    return f"body.operation.{name}" if single else f"body.operation.{index}.{name}"


def _request_field(problem: mb.Problem, body: CommonIn, single: bool) -> str:
    """The model's field name as a path in the request body."""
    name = problem.field
    if problem.op_index is not None:
        return _op_field(single, problem.op_index, name)
    if name == "operation":
        return "body.operation"
    match = _PER_SUPPORT.fullmatch(name)
    if match:
        given = body.ground.compressibility_mn_per_m3
        if given is None:
            return "body.ground.ground_class"
        if isinstance(given, list):
            return f"body.ground.compressibility_mn_per_m3.{match[1]}"
        return "body.ground.compressibility_mn_per_m3"
    if name.startswith("slope_"):
        return "body.slope." + name.removeprefix("slope_")
    return "body." + name
