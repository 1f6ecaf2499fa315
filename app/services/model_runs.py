"""Runs the compiled model for a normalised request and maps its results to plain JSON.

Imported by the compute workers only (preloaded at their start): it loads the compiled model.
The web process reaches it through the worker functions of ``model_bridge``. Errors are left to
the caller (``model_bridge`` translates them); no physics here, only calls and field mapping.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
from typing import Any

import numpy as np

from app.services.model_bridge import (
    COORDINATE_INFO,
    MAX_SAMPLES,
    SUPPORT_IDS,
    SUPPORT_POSITIONS,
    Norm,
    configuration,
    crane_of,
    operations,
    plain,
    support_id,
    support_position,
    versions,
)
from model.chart import cell
from model.errors import InputRangeError
from model.layout import ROPE
from model.operations import profiles
from model.search import max_load
from model.simulation import SimulationResult, default_duration_s, initial_static, simulate
from model.types import LiftQuery, Reserve, Scenario

LIFTOFF_NOTE = (
    "The simulation stops at the first lift-off of a support: after it the support model "
    "(linear ground springs) is no longer valid, so no later motion is reported."
)
ENERGY_TERMS = {
    "kinetic": "kinetic energy E_k",
    "potential_gravity": "gravitational potential energy, relative to the static state",
    "potential_elastic": "elastic potential energy, relative to the static state",
    "dissipated": "energy dissipated by the dampers since t = 0",
    "drive_work": "work done by the drives since t = 0",
    "contact_work": "work done by the load-ground contact since t = 0",
    "balance": "E_k + E_p + dissipated - drive work - contact work (constant if consistent)",
}


# -- maximum load --------------------------------------------------------------------------------


def lift_query(norm: Norm) -> LiftQuery:
    reserve = norm["reserve"]
    return LiftQuery(
        config=configuration(norm),
        radius_m=norm["radius_m"],
        boom_length_m=norm["boom_length_m"],
        operations=operations(norm),
        variant=norm["model"],
        reserve=Reserve(
            force_n=reserve["force_n"], fraction_of_static=reserve["fraction_of_static"]
        ),
        slew_start_deg=norm["slew_start_deg"],
        rope_length_m=norm["rope_length_m"],
        ground_allowable_kpa=norm["ground"]["allowable_kpa"],
    )


def max_load_answer(norm: Norm) -> dict[str, Any]:
    a = max_load(lift_query(norm))
    limits = dataclasses.asdict(a.static_limits)
    limits["lift_off_support_position"] = support_position(limits["lift_off_support"])
    limits["lift_off_support"] = support_id(limits["lift_off_support"])
    answer: dict[str, Any] = plain(
        {
            "max_load_kg": a.max_load_kg,
            "limit": a.limit,
            "message": a.message,
            "governing_support": support_id(a.governing_support),
            "governing_support_position": a.governing_support_name,
            "bracket_kg": list(a.bracket_kg),
            "iterations": a.iterations,
            "simulations": a.simulations,
            "min_support_force_n": a.min_support_force_n,
            "min_support_force_time_s": a.min_support_force_time_s,
            "min_support_force_slew_deg": a.min_support_force_slew_deg,
            "peak_support_force_n": a.peak_support_force_n,
            "static_support_force_n": a.static_support_force_n,
            "reserve_n": a.reserve_n,
            "dynamic_factor_support": a.dynamic_factor_support,
            "dynamic_factor_boom": a.dynamic_factor_boom,
            "hoisting_factor_simulated": a.hoisting_factor_simulated,
            "hoisting_factor_en13001_hc2": a.hoisting_factor_en13001_hc2,
            "static_limits": limits,
            "pad_pressure_kpa": a.pad_pressure_kpa,
            "ground_allowable_kpa": a.ground_allowable_kpa,
            "warnings": a.warnings,
            "upper_end_reason": a.upper_end_reason,
            "probes": [
                {"load_kg": load, "permitted": ok, "reason": reason}
                for load, ok, reason in a.probes
            ],
            "versions": a.versions,
            "inputs": dict(norm),
            "elapsed_s": a.elapsed_s,
        }
    )
    return answer


def chart_cell(norm: Norm) -> dict[str, Any]:
    c = cell(lift_query(norm), norm["radius_m"], norm["boom_length_m"])
    index = SUPPORT_POSITIONS.index(c.governing_support) if c.governing_support else None
    result: dict[str, Any] = plain(
        {
            "radius_m": c.radius_m,
            "boom_length_m": c.boom_length_m,
            "max_load_kg": c.max_load_kg,
            "limit": c.limit,
            "governing_support": support_id(index),
            "governing_support_position": c.governing_support,
            "error": c.error,
        }
    )
    return result


# -- simulation ----------------------------------------------------------------------------------


def run_simulation(norm: Norm) -> tuple[SimulationResult, float]:
    """(result, duration) with the sample budget checked before integrating."""
    scenario = Scenario(
        config=configuration(norm, norm["load_kg"]),
        boom_length_m=norm["boom_length_m"],
        radius_m=norm["radius_m"],
        elevation_deg=None,
        rope_length_m=norm["rope_length_m"],
        slew_start_deg=norm["slew_start_deg"],
        operations=operations(norm),
        variant=norm["model"],
        initial_sway_deg=(norm["initial_sway_deg"][0], norm["initial_sway_deg"][1]),
    )
    static = initial_static(scenario)
    duration = norm["duration_s"]
    if duration is None:
        motion = profiles(scenario.operations, crane_of(norm))
        duration = default_duration_s(scenario, motion, float(static.q[ROPE]))
        if duration > 600.0:
            raise InputRangeError(
                "operation",
                round(duration, 1),
                "operations lasting at most 600 s (motion plus run-out)",
                "the operation takes too long to simulate: shorten it or move faster",
            )
    dt = norm["sample_interval_s"]
    samples = math.floor(duration / dt) + 1
    if samples > MAX_SAMPLES:
        raise InputRangeError(
            "sample_interval_s",
            dt,
            f">= {duration / (MAX_SAMPLES - 1):.4g} s for a duration of {duration:.4g} s",
            f"{samples} samples requested; at most {MAX_SAMPLES} are returned",
        )
    result = simulate(
        scenario, duration_s=duration, sample_dt_s=dt, stop_on_liftoff=True, static=static
    )
    return result, duration


def _series(values: np.ndarray, unit: str, description: str) -> dict[str, Any]:
    return {"unit": unit, "description": description, "values": plain(values)}


def simulation_json(norm: Norm) -> dict[str, Any]:
    r, duration = run_simulation(norm)
    st = r.static
    coordinates = {
        name: _series(r.q[:, i], unit, text) for i, (name, unit, text) in enumerate(COORDINATE_INFO)
    }
    supports = {
        sid: {
            "position": SUPPORT_POSITIONS[i],
            "unit": "N",
            "description": f"ground reaction c_t,{i} xi_{i} under support {sid}",
            "values": plain(r.support_forces_n[:, i]),
        }
        for i, sid in enumerate(SUPPORT_IDS)
    }
    energy_arrays = {
        "kinetic": r.kinetic_j,
        "potential_gravity": r.potential_gravity_j,
        "potential_elastic": r.potential_elastic_j,
        "dissipated": r.dissipated_j,
        "drive_work": r.drive_work_j,
        "contact_work": r.contact_work_j,
        "balance": r.energy_balance_j,
    }
    return {
        "time_s": plain(r.time_s),
        "coordinates": coordinates,
        "support_forces": supports,
        "energy": {k: _series(v, "J", ENERGY_TERMS[k]) for k, v in energy_arrays.items()},
        "rope_force_n": _series(r.rope_force_n, "N", "rope force at the load"),
        "load_contact_force_n": _series(
            r.load_contact_force_n, "N", "ground reaction on a load resting on the ground"
        ),
        "outcome": plain(
            {
                "ended": r.ended,
                "lifted_off": r.lifted_off,
                "liftoff_support": support_id(r.liftoff_support),
                "liftoff_support_position": support_position(r.liftoff_support),
                "liftoff_time_s": r.liftoff_time_s,
                "t_final_s": r.t_final_s,
                "min_support_force_n": r.min_support_force_n,
                "min_support_force_time_s": r.min_support_force_time_s,
                "max_support_force_n": r.max_support_force_n,
                "max_rope_force_n": r.max_rope_force_n,
                "note": LIFTOFF_NOTE,
            }
        ),
        "static": plain(
            {
                "support_forces_n": st.support_forces_n,
                "radius_m": st.radius_m,
                "elevation_deg": math.degrees(st.elevation_rad),
                "coordinates": {name: st.q[i] for i, (name, _, _) in enumerate(COORDINATE_INFO)},
            }
        ),
        "duration_s": duration,
        "sample_interval_s": norm["sample_interval_s"],
        "n_samples": len(r.time_s),
        "n_steps": r.n_steps,
        "n_rhs": r.n_rhs,
        "versions": versions(norm),
        "inputs": dict(norm),
    }


def csv_columns() -> list[str]:
    return [
        "time_s",
        *(f"{name}_{unit}" for name, unit, _ in COORDINATE_INFO),
        *(f"support_force_{sid}_n" for sid in SUPPORT_IDS),
        *(f"{k}_j" for k in ENERGY_TERMS),
        "rope_force_n",
        "load_contact_force_n",
    ]


def simulation_csv(norm: Norm) -> str:
    r, _ = run_simulation(norm)
    table = np.column_stack(
        [
            r.time_s,
            r.q,
            r.support_forces_n,
            r.kinetic_j,
            r.potential_gravity_j,
            r.potential_elastic_j,
            r.dissipated_j,
            r.drive_work_j,
            r.contact_work_j,
            r.energy_balance_j,
            r.rope_force_n,
            r.load_contact_force_n,
        ]
    )
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(csv_columns())
    for row in table:
        writer.writerow([f"{x:.9g}" for x in row])
    return out.getvalue()


def simulation_plot(norm: Norm, image_format: str, series: list[str]) -> bytes:
    from app.services import plotting

    r, _ = run_simulation(norm)
    lines: list[plotting.Line] = []
    for name in series:
        if name in SUPPORT_IDS:
            i = SUPPORT_IDS.index(name)
            label = f"{name} ({SUPPORT_POSITIONS[i]}) support force"
            lines.append(plotting.Line(label, "kN", r.support_forces_n[:, i] / 1e3))
        else:
            i = int(name.removeprefix("xi_"))
            coord, unit, text = COORDINATE_INFO[i]
            lines.append(plotting.Line(f"{coord}: {text}", unit, r.q[:, i]))
    c = crane_of(norm)
    kinds = "+".join(op["type"] for op in norm["operations"])
    title = (
        f"{c.name}: {kinds}, load {norm['load_kg']:.0f} kg, radius {norm['radius_m']:g} m, "
        f"boom {norm['boom_length_m']:g} m"
    )
    note = None
    if r.lifted_off and r.liftoff_time_s is not None:
        note = (r.liftoff_time_s, f"lift-off of {support_id(r.liftoff_support)}: simulation ends")
    return plotting.render(r.time_s, lines, title, image_format, note)
