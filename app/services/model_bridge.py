"""The web layer's door to the physics package (``model/``).

Only this module and ``app/services/model_runs.py`` import ``model``. This module imports the
LIGHT parts only (parameter sets, ground classes, variants, operations, the validated range:
pure Python and JSON), so the web process starts even when the compiled model is missing and
``/readyz`` can say so. The heavy parts (statics, simulation, search: compiled code) are in
``model_runs``, imported inside the worker functions below and preloaded by every worker.

Worker functions (handed to ``ComputePool.submit``) are module-level, take and return plain
JSON-able data, and translate the model's errors inside the worker (``model.errors`` types do
not survive the process boundary as such): ``InputRangeError`` becomes a 422 naming the request
field, a failed or out-of-range simulation (``IntegrationError``) and a missing static
equilibrium become a 422 on the whole body.

A "normalised request" (``norm``) is the dict built by ``app.services.normalise``: defaults
filled, ground class resolved, compressibility expanded to four values, operations as a list.
"""

from __future__ import annotations

import importlib.util
import math
import os
import time
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

from app.core.domain import DomainInputError, translate_domain_errors
from model.configuration import Configuration
from model.crane import DEFAULT_CRANE_ID, CraneParameters, catalogue, get_crane
from model.errors import CraneModelError, InputRangeError, IntegrationError
from model.ground import GROUND_CLASSES
from model.layout import COORDINATES, INPUTS_SHA256, SUPPORT_NAMES
from model.operations import (
    Driving,
    Hoisting,
    Luffing,
    Operation,
    Slewing,
    Static,
    Telescoping,
    profiles,
)
from model.validated_range import COMPRESSIBILITY_MN_PER_M3, SLOPE_DEG, check_configuration
from model.variants import VARIANTS, get_variant

Norm = Mapping[str, Any]

# -- facts the request schemas quote (computed once from the shipped parameter sets) -----------

CRANE_IDS: tuple[str, ...] = tuple(catalogue())
DEFAULT_CRANE = DEFAULT_CRANE_ID
GROUND_CLASS_NAMES: tuple[str, ...] = tuple(GROUND_CLASSES)
VARIANT_NAMES: tuple[str, ...] = tuple(VARIANTS)
COMPRESSIBILITY_RANGE: tuple[float, float] = COMPRESSIBILITY_MN_PER_M3
SLOPE_MAX_DEG: float = SLOPE_DEG
BOOM_LENGTH_RANGE_M: tuple[float, float] = (
    min(c["boom_length_min_m"] for c in catalogue().values()),
    max(c["boom_length_max_m"] for c in catalogue().values()),
)
LOAD_MAX_KG: float = max(c["rated_capacity_kg"] for c in catalogue().values())
COORDINATE_INFO: tuple[tuple[str, str, str], ...] = tuple(COORDINATES)
SUPPORT_IDS: tuple[str, ...] = tuple(f"S{i}" for i in range(len(SUPPORT_NAMES)))
SUPPORT_POSITIONS: tuple[str, ...] = tuple(SUPPORT_NAMES)
MAX_SAMPLES = 20_000
CACHE_VERSION = "|".join(
    [f"inputs={INPUTS_SHA256}"] + [f"{c.crane_id}@{c.version}" for c in catalogue().values()]
)
"""Changes whenever a cached answer could: compiled model inputs or any parameter set."""

OPERATION_TYPES: dict[str, type[Operation]] = {
    "static": Static,
    "slewing": Slewing,
    "luffing": Luffing,
    "hoisting": Hoisting,
    "telescoping": Telescoping,
    "driving": Driving,
}


def support_id(index: int | None) -> str | None:
    return None if index is None else f"S{index}"


def support_position(index: int | None) -> str | None:
    return None if index is None else SUPPORT_NAMES[index]


def model_info() -> dict[str, Any]:
    """Identity of the model behind the service (``/readyz``; raises if it cannot load)."""
    if importlib.util.find_spec("model.native._crane") is None:
        raise RuntimeError("the compiled model is missing: run `python -m model.native.build`")
    import model.native.loader  # noqa: F401  (loads the compiled model: proves it works)
    from model.version import CODE_VERSION

    return {
        "name": "truck-crane dynamic model, 18 generalized coordinates (Mijailovic)",
        "version": CODE_VERSION,
        "code_version": CODE_VERSION,
        "model_inputs_sha256": INPUTS_SHA256,
        "default_crane": DEFAULT_CRANE_ID,
        "cranes": [
            {"id": c.crane_id, "name": c.name, "parameter_set_version": c.version}
            for c in catalogue().values()
        ],
        "variants": list(VARIANTS),
        "physics_loaded": True,
    }


def versions(norm: Norm) -> dict[str, str]:
    """The ``versions`` block of an answer (crane, parameter set, variant, model, code)."""
    from model.version import CODE_VERSION

    crane = get_crane(norm["crane"])
    return {
        "crane_id": crane.crane_id,
        "parameter_set_version": crane.version,
        "model_variant": norm["model"],
        "model_inputs_sha256": INPUTS_SHA256,
        "code_version": CODE_VERSION,
    }


# -- catalogue views (cheap; answered in the web process) -------------------------------------


def crane_summaries() -> list[dict[str, str]]:
    return [
        {"id": c.crane_id, "name": c.name, "version": c.version, "description": c.description}
        for c in catalogue().values()
    ]


def crane_detail(crane_id: str) -> dict[str, Any] | None:
    crane = catalogue().get(crane_id)
    return None if crane is None else crane.as_json()


def ground_classes() -> list[dict[str, Any]]:
    lo, hi = COMPRESSIBILITY_MN_PER_M3
    return [
        {
            "name": g.name,
            "allowable_kpa": g.allowable_kpa,
            "compressibility_mn_per_m3": g.compressibility_mn_per_m3,
            "within_validated_range": lo <= g.compressibility_mn_per_m3 <= hi,
            "source": g.source,
        }
        for g in GROUND_CLASSES.values()
    ]


def ground_class(name: str) -> tuple[float, float]:
    """(compressibility MN/m3, allowable pressure kPa) of a named ground class."""
    g = GROUND_CLASSES[name]
    return g.compressibility_mn_per_m3, g.allowable_kpa


def variant_summaries() -> list[dict[str, Any]]:
    return [
        {
            "name": v.name,
            "description": v.description,
            "free_coordinates": [f"xi_{i}" for i in sorted(v.free)],
            "compliant_drives": v.compliant_drives,
        }
        for v in VARIANTS.values()
    ]


def crane_value(crane_id: str, name: str) -> float:
    return get_crane(crane_id)[name]


# -- building model objects from a normalised request ------------------------------------------


def crane_of(norm: Norm) -> CraneParameters:
    return get_crane(norm["crane"])


def configuration(norm: Norm, load_kg: float = 0.0) -> Configuration:
    g, s = norm["ground"], norm["slope"]
    c0, c1, c2, c3 = (float(v) for v in g["compressibility_mn_per_m3"])
    return Configuration(
        crane=crane_of(norm),
        support=norm["support"],
        compressibility_mn_per_m3=(c0, c1, c2, c3),
        slope_longitudinal_deg=s["longitudinal_deg"],
        slope_transverse_deg=s["transverse_deg"],
        load_kg=load_kg,
    )


def operation(item: Mapping[str, Any]) -> Operation:
    fields = {k: v for k, v in item.items() if k != "type"}
    return OPERATION_TYPES[item["type"]](**fields)


def operations(norm: Norm) -> tuple[Operation, ...]:
    return tuple(operation(item) for item in norm["operations"])


@dataclass(frozen=True)
class Problem:
    """An input the model refuses: its own field name (``op_index``: which operation)."""

    field: str
    value: Any
    allowed: str
    message: str
    op_index: int | None = None


def input_problem(norm: Norm) -> Problem | None:
    """The first input the model would refuse before simulating (web process, microseconds):
    validated range of ground and slope, load, model variant, each operation's speeds, ramps
    and start time against the crane's data, one operation per drive."""
    try:
        check_configuration(configuration(norm, float(norm.get("load_kg", 0.0))))
        get_variant(norm["model"])
    except InputRangeError as exc:
        return Problem(exc.field, exc.value, exc.allowed, exc.message)
    crane, ops = crane_of(norm), operations(norm)
    for index, op in enumerate(ops):
        try:
            profiles((op,), crane)
        except InputRangeError as exc:
            return Problem(exc.field, exc.value, exc.allowed, exc.message, index)
    try:
        profiles(ops, crane)
    except InputRangeError as exc:
        return Problem(exc.field, exc.value, exc.allowed, exc.message)
    return None


# -- worker functions ----------------------------------------------------------------------------


@contextmanager
def _translated() -> Iterator[None]:
    """Model errors -> DomainInputError (HTTP 422), inside the worker."""
    with translate_domain_errors("body."):
        try:
            yield
        except IntegrationError as exc:
            raise DomainInputError(
                "body",
                None,
                "inputs whose simulation stays inside the model's validated range",
                f"the simulation failed at t = {exc.t_s:.2f} s: {exc.reason}",
            ) from exc
        except InputRangeError:
            raise
        except CraneModelError as exc:  # e.g. no static equilibrium: the crane tips statically
            raise DomainInputError(
                "body", None, "a configuration with a static equilibrium", str(exc)
            ) from exc


def compute_max_load(norm: Norm) -> dict[str, Any]:
    """The ``/v1/max-load`` answer (JSON-able) for a normalised request."""
    with _translated():
        from app.services import model_runs

        return model_runs.max_load_answer(norm)


def compute_chart_cell(norm: Norm) -> dict[str, Any]:
    """One load-chart cell (radius_m, boom_length_m in ``norm``); unreachable: ``error`` set."""
    with _translated():
        from app.services import model_runs

        return model_runs.chart_cell(norm)


def compute_simulation(norm: Norm, output: str = "json") -> Any:
    """Time histories: a dict (``json``) or CSV text (``csv``)."""
    with _translated():
        from app.services import model_runs

        if output == "csv":
            return model_runs.simulation_csv(norm)
        return model_runs.simulation_json(norm)


def compute_plot(norm: Norm, image_format: str, series: list[str]) -> bytes:
    """A PNG or SVG plot of the simulation (rendered here, in the worker, with Agg)."""
    with _translated():
        from app.services import model_runs

        return model_runs.simulation_plot(norm, image_format, series)


def chart_csv_text(cells: list[Mapping[str, Any]]) -> str:
    """The model's CSV of a finished chart (``model.chart.chart_csv``)."""
    from model.chart import ChartCell, chart_csv

    return chart_csv(
        [
            ChartCell(
                radius_m=c["radius_m"],
                boom_length_m=c["boom_length_m"],
                max_load_kg=c["max_load_kg"],
                limit=c["limit"],
                governing_support=c["governing_support_position"],
                error=c["error"],
            )
            for c in cells
        ]
    )


def plain(value: Any) -> Any:
    """numpy scalars/arrays and tuples -> plain JSON; inf and NaN -> None."""
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, int):
        return value
    if hasattr(value, "tolist"):  # numpy scalar or array
        return plain(value.tolist())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, Mapping):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [plain(v) for v in value]
    return value


# ---------------------------------------------------------------------------------------------
# Test helpers: used only by the /v1/_test/* routes (CRANE_ENABLE_TEST_ROUTES=1) and api_tests.
# ---------------------------------------------------------------------------------------------

MODEL_VERSION = CACHE_VERSION  # the test routes' cache version
_ITERATIONS_PER_UNIT = 10_000_000


class _ExampleRangeError(Exception):
    """Shaped like model.errors.InputRangeError (including its unpicklable constructor)."""

    def __init__(self, field: str, value: object, allowed: str, message: str) -> None:
        super().__init__(f"{field}={value!r}: {message}")
        self.field, self.value, self.allowed, self.message = field, value, allowed, message


def example_compute(x: float) -> float:
    """CPU-bound stand-in for a simulation: about 0.3 s per unit of ``|x|``.

    Returns ``x**2`` (summed the slow way). For ``x < 0`` it raises a model-style range error,
    translated to :class:`DomainInputError`, so the tests check that path end to end (422).
    """
    with translate_domain_errors("body."):
        if x < 0:
            raise _ExampleRangeError("x", x, "0 <= value", "the test model is defined for x >= 0")
    n = int(_ITERATIONS_PER_UNIT * x) + 1
    step = x / n
    acc = 0.0
    for _ in range(n):
        acc += step
    return acc * acc


def crash_worker() -> None:
    """Kill the worker process abruptly (as a segfault or the OOM killer would)."""
    os._exit(1)


def sleep_forever() -> None:
    """Never return (until the pool kills the worker). Exits if the parent process is gone."""
    parent = os.getppid()
    while os.getppid() == parent:
        time.sleep(0.2)


def sympy_loaded() -> bool:
    """True when sympy has been imported into the current process."""
    import sys

    return "sympy" in sys.modules


def worker_pid() -> int:
    return os.getpid()
