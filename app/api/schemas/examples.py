"""Worked request examples shown in the API docs (``openapi_examples``)."""

from __future__ import annotations

from typing import Any

from fastapi.openapi.models import Example

PAPER_SLEWING: dict[str, Any] = {
    "radius_m": 9.0,
    "boom_length_m": 14.0,
    "ground": {"compressibility_mn_per_m3": 50.0, "mat_area_m2": 1.0},
    "operation": {"type": "slewing", "angle_deg": 120.0, "speed_rad_per_s": 0.0675},
}

MAX_LOAD_EXAMPLES: dict[str, Example] = {
    "paper-slewing": Example(
        summary="The paper's slewing case",
        description="Radius 9 m, boom 14 m, ground 50 MN/m3 under every pad, slewing 120 deg "
        "at 0.0675 rad/s from over the rear.",
        value=PAPER_SLEWING,
    ),
    "soft-rear-left": Example(
        summary="Fill under the rear-left pad",
        description="30 MN/m3 under S1 (rear-left), 80 elsewhere; stiff-clay allowable "
        "pressure for the pad warnings; keep 5 kN on every pad.",
        value={
            "radius_m": 9.0,
            "boom_length_m": 14.0,
            "ground": {
                "compressibility_mn_per_m3": [80, 30, 80, 80],
                "ground_class": "stiff clay",
                "mat_area_m2": 2.0,
            },
            "operation": {"type": "slewing", "angle_deg": 120.0},
            "reserve": {"force_n": 5000.0},
        },
    ),
    "lift-off-the-ground": Example(
        summary="Hoist a load off the ground (slack rope)",
        value={
            "radius_m": 7.0,
            "boom_length_m": 12.0,
            "ground": {"ground_class": "compacted gravel", "mat_area_m2": 1.0},
            "operation": {"type": "hoisting", "distance_m": 1.0, "load_on_ground": True},
        },
    ),
    "slew-and-hoist": Example(
        summary="Slewing and hoisting together",
        value={
            "radius_m": 8.0,
            "boom_length_m": 14.0,
            "ground": {"compressibility_mn_per_m3": 60.0, "mat_area_m2": 1.0},
            "operation": [
                {"type": "slewing", "angle_deg": 90.0},
                {"type": "hoisting", "distance_m": 2.0},
            ],
            "slope": {"longitudinal_deg": 0.5, "transverse_deg": 0.0},
        },
    ),
    "pick-and-carry": Example(
        summary="Drive 5 m on tyres with the load",
        value={
            "radius_m": 5.0,
            "boom_length_m": 10.0,
            "support": "tyres",
            "ground": {"ground_class": "asphalt"},
            "operation": {"type": "driving", "distance_m": 5.0, "speed_m_per_s": 0.3},
        },
    ),
}

SIMULATE_EXAMPLES: dict[str, Example] = {
    "paper-slewing-3t": Example(
        summary="The paper's slewing case with 3 t",
        value={**PAPER_SLEWING, "load_kg": 3000.0, "sample_interval_s": 0.05},
    ),
    "sway-start": Example(
        summary="Static crane, load released with 10 deg sway",
        value={
            "radius_m": 9.0,
            "boom_length_m": 14.0,
            "ground": {"compressibility_mn_per_m3": 50.0, "mat_area_m2": 1.0},
            "operation": {"type": "static"},
            "load_kg": 2000.0,
            "duration_s": 20.0,
            "initial_sway_deg": [10.0, 0.0],
            "sample_interval_s": 0.02,
        },
    ),
}

LOAD_CHART_EXAMPLES: dict[str, Example] = {
    "small-direct": Example(
        summary="2 x 2 chart (answered directly, 200)",
        value={
            "radii_m": [6.0, 9.0],
            "boom_lengths_m": [12.0, 14.0],
            "ground": {"compressibility_mn_per_m3": 50.0, "mat_area_m2": 1.0},
            "operation": {"type": "slewing", "angle_deg": 120.0},
        },
    ),
    "job": Example(
        summary="3 x 4 chart on soft clay known to 12-24 MN/m3 (a background job, 202)",
        value={
            "radii_m": [4.0, 6.0, 8.0, 10.0],
            "boom_lengths_m": [10.0, 14.0, 18.0],
            "ground": {
                "compressibility_mn_per_m3": {"min": 12.0, "max": 24.0},
                "ground_class": "soft clay",
            },
            "operation": {"type": "slewing", "angle_deg": 180.0},
        },
    ),
}
