"""Worker side of ``/v1/simulate``: run one simulation and lay out its time histories.

Imported in the compute workers only (it loads the compiled model); the web process names these
functions through ``app.services.tasks``. No physics here: calls into ``model`` and the layout.
"""

from __future__ import annotations

import csv
import io
import math
from typing import Any

import numpy as np

from app.services import plotting
from app.services.catalogue import SUPPORT_IDS, model_identity, support_id
from app.services.tasks import SimulationRun
from model.bounds import MAX_SAMPLES
from model.layout import COORDINATES, SUPPORT_NAMES
from model.native.loader import BUILD
from model.native_job import LANES
from model.simulation import SimulationResult, simulate

LIFTOFF_NOTE = (
    "The simulation stops at the first lift-off of a support: after it the support model "
    "(linear ground springs) is no longer valid, so no later motion is reported."
)
# the result's own values, as they are (infinities as null)
OUTCOME = ("ended", "lifted_off", "liftoff_time_s", "t_final_s", "min_support_force_n",
           "min_support_force_time_s", "max_support_force_n", "max_rope_force_n")  # fmt: skip
ENERGY_TERMS = {
    "kinetic": "kinetic energy E_k",
    "potential_gravity": "gravitational potential energy, relative to the static state",
    "potential_elastic": "elastic potential energy, relative to the static state",
    "dissipated": "energy dissipated by the dampers since t = 0",
    "drive_work": "work done by the drives since t = 0",
    "contact_work": "work done by the load-ground contact since t = 0",
    "balance": "E_k + E_p + dissipated - drive work - contact work (constant if consistent)",
}


def model_info() -> dict[str, Any]:
    """The model's identity, from a worker that has loaded the compiled code (``/readyz``)."""
    return {**model_identity(), "physics_loaded": True, "native_build": BUILD, "lanes": LANES}


def run(job: SimulationRun) -> SimulationResult:
    """The simulation asked for; the model checks its time and the answer's sample budget."""
    return simulate(
        job.scenario,
        duration_s=job.duration_s,
        sample_dt_s=job.sample_interval_s,
        stop_on_liftoff=True,
        max_samples=MAX_SAMPLES,
    )


def _series(values: np.ndarray, unit: str, description: str) -> dict[str, Any]:
    return {"unit": unit, "description": description, "values": _finite(values)}


def _finite(values: Any) -> Any:
    """numpy -> plain lists; inf and NaN -> None."""
    if hasattr(values, "tolist"):
        values = values.tolist()
    if isinstance(values, list):
        return [_finite(v) for v in values]
    if isinstance(values, float) and not math.isfinite(values):
        return None
    return values


def simulation_json(job: SimulationRun) -> dict[str, Any]:
    r = run(job)
    st = r.static
    return {
        "time_s": _finite(r.time_s),
        "coordinates": {
            name: _series(r.q[:, i], unit, text) for i, (name, unit, text) in enumerate(COORDINATES)
        },
        "support_forces": {
            sid: {
                "position": SUPPORT_NAMES[i],
                **_series(
                    r.support_forces_n[:, i],
                    "N",
                    f"ground reaction c_t,{i} xi_{i} under support {sid}",
                ),
            }
            for i, sid in enumerate(SUPPORT_IDS)
        },
        "energy": {k: _series(v, "J", ENERGY_TERMS[k]) for k, v in _energies(r).items()},
        "rope_force_n": _series(r.rope_force_n, "N", "rope force at the load"),
        "load_contact_force_n": _series(
            r.load_contact_force_n, "N", "ground reaction on a load resting on the ground"
        ),
        "outcome": {
            **{name: _finite(getattr(r, name)) for name in OUTCOME},
            "liftoff_support": support_id(r.liftoff_support),
            "liftoff_support_position": _position(r.liftoff_support),
            "hold_min_support_force_n": (
                _finite(r.hold.min_support_force_n) if r.hold is not None else None
            ),
            "hold_leaves_validated_range": r.hold.leaves_range if r.hold is not None else None,
            "note": LIFTOFF_NOTE,
        },
        "static": {
            "support_forces_n": _finite(st.support_forces_n),
            "radius_m": st.radius_m,
            "elevation_deg": math.degrees(st.elevation_rad),
            "coordinates": {n: float(st.q[i]) for i, (n, _, _) in enumerate(COORDINATES)},
        },
        "duration_s": r.duration_s,
        "sample_interval_s": job.sample_interval_s,
        "n_samples": len(r.time_s),
        "n_steps": r.n_steps,
        "n_rhs": r.n_rhs,
    }


def _position(index: int | None) -> str | None:
    return None if index is None else SUPPORT_NAMES[index]


def _energies(r: SimulationResult) -> dict[str, np.ndarray]:
    """Each ENERGY_TERMS series, J: the result's ``<term>_j`` (the balance: energy_balance_j)."""
    return {k: getattr(r, "energy_balance_j" if k == "balance" else f"{k}_j") for k in ENERGY_TERMS}


def simulation_csv(job: SimulationRun) -> str:
    r = run(job)
    columns = [
        "time_s",
        *(f"{name}_{unit}" for name, unit, _ in COORDINATES),
        *(f"support_force_{sid}_n" for sid in SUPPORT_IDS),
        *(f"{k}_j" for k in ENERGY_TERMS),
        "rope_force_n",
        "load_contact_force_n",
    ]
    table = np.column_stack(
        [r.time_s, r.q, r.support_forces_n, *_energies(r).values(), r.rope_force_n,
         r.load_contact_force_n]
    )  # fmt: skip
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(columns)
    for row in table:
        writer.writerow([f"{x:.9g}" for x in row])
    return out.getvalue()


def simulation_plot(job: SimulationRun, image_format: str, series: list[str]) -> bytes:
    r = run(job)
    lines: list[plotting.Line] = []
    for name in series:
        if name in SUPPORT_IDS:
            i = SUPPORT_IDS.index(name)
            label = f"{name} ({SUPPORT_NAMES[i]}) support force"
            lines.append(plotting.Line(label, "kN", r.support_forces_n[:, i] / 1e3))
        else:
            i = int(name.removeprefix("xi_"))
            coord, unit, text = COORDINATES[i]
            lines.append(plotting.Line(f"{coord}: {text}", unit, r.q[:, i]))
    s = job.scenario
    kinds = "+".join(op.type for op in s.operations)
    title = (
        f"{s.config.crane.name}: {kinds}, load {s.config.load_kg:.0f} kg, radius "
        f"{s.radius_m:g} m, boom {s.boom_length_m:g} m"
    )
    note = None
    if r.lifted_off and r.liftoff_time_s is not None:
        note = (r.liftoff_time_s, f"lift-off of {support_id(r.liftoff_support)}: simulation ends")
    return plotting.render(r.time_s, lines, title, image_format, note)
