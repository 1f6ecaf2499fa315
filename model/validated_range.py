"""The range the model was built and checked for. Inputs outside it are refused, not answered."""

from __future__ import annotations

import math

import numpy as np

from model.configuration import Configuration
from model.errors import InputRangeError
from model.layout import N
from model.types import Scenario

COMPRESSIBILITY_MN_PER_M3 = (10.0, 250.0)  # paper: 30-100; Bowles' table: 5-128
MAT_AREA_M2 = (0.05, 9.0)  # a single pad to a 3 m x 3 m mat
DURATION_RANGE_S = (0.1, 600.0)  # simulated time of one simulation
SLOPE_DEG = 2.0  # |alpha_1|, |alpha_2|: cranes are set up level within ~1 deg
GROUND_DEFLECTION_MAX_M = 0.15  # linear subgrade reaction beyond this is not credible
BEAM_DEFLECTION_MAX_M = 0.05
BOOM_SLOPE_MAX_RAD = 0.06  # tip deflection up to 6 % of the boom length
SWAY_MAX_RAD = math.radians(25.0)
BEARING_TILT_MAX_RAD = 0.02


def check_configuration(cfg: Configuration) -> None:
    lo, hi = COMPRESSIBILITY_MN_PER_M3
    for i, cp in enumerate(cfg.compressibility_mn_per_m3):
        if not (math.isfinite(cp) and lo <= cp <= hi):
            raise InputRangeError(
                f"ground.compressibility_mn_per_m3[{i}]",
                cp,
                f"{lo} to {hi} MN/m3",
                "ground compressibility outside the validated range",
            )
    for name, value in (
        ("slope.longitudinal_deg", cfg.slope_longitudinal_deg),  # field paths as in a request
        ("slope.transverse_deg", cfg.slope_transverse_deg),
    ):
        if not (math.isfinite(value) and abs(value) <= SLOPE_DEG):
            raise InputRangeError(
                name, value, f"-{SLOPE_DEG} to {SLOPE_DEG} deg", "slope too steep"
            )
    if cfg.mat_area_m2 is not None:
        lo_a, hi_a = MAT_AREA_M2
        for i, area in enumerate(cfg.mat_area_m2):
            if not (math.isfinite(area) and lo_a <= area <= hi_a):
                raise InputRangeError(
                    f"ground.mat_area_m2[{i}]",
                    area,
                    f"{lo_a} to {hi_a} m2",
                    "mat area out of range",
                )
    cap = cfg.crane["rated_capacity_kg"]
    if not (math.isfinite(cfg.load_kg) and 0.0 <= cfg.load_kg <= cap):
        raise InputRangeError("load_kg", cfg.load_kg, f"0 to {cap} kg", "load outside the capacity")


def coordinate_bounds(cfg: Configuration, boom_length_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bound of every coordinate during a simulation (validated range)."""
    c = cfg.crane
    lo, hi = np.full(N, -np.inf), np.full(N, np.inf)
    lo[0:4], hi[0:4] = -GROUND_DEFLECTION_MAX_M, GROUND_DEFLECTION_MAX_M
    lo[4:7], hi[4:7] = -BEAM_DEFLECTION_MAX_M, BEAM_DEFLECTION_MAX_M
    lo[7:9], hi[7:9] = -BOOM_SLOPE_MAX_RAD, BOOM_SLOPE_MAX_RAD
    lo[9:11], hi[9:11] = -SWAY_MAX_RAD, SWAY_MAX_RAD
    lo[11], hi[11] = -4 * math.pi, 4 * math.pi
    lo[12] = math.radians(c["boom_elevation_min_deg"] - 5.0)
    hi[12] = math.radians(c["boom_elevation_max_deg"] + 5.0)
    lo[13], hi[13] = 0.3, 80.0
    lo[14], hi[14] = -BEARING_TILT_MAX_RAD, BEARING_TILT_MAX_RAD
    lo[15], hi[15] = c["boom_length_min_m"] - 0.05, c["boom_length_max_m"] + 0.05
    lo[16], hi[16] = -200.0, 200.0
    lo[17], hi[17] = -1.0, 1.0
    return lo, hi


def check_operation_range(
    scenario: Scenario, elevation_rad: float, length: float, rope: float, load_height_m: float
) -> None:
    """Refuse operations whose end lies outside the crane's range (before simulating), from the
    static start: boom elevation (rad), boom length (m), rope tip-to-load (m), load height (m)."""
    from model.operations import Driving, Hoisting, Luffing, Telescoping

    c = scenario.config.crane
    e0 = math.degrees(elevation_rad)
    e_lo, e_hi = c["boom_elevation_min_deg"], c["boom_elevation_max_deg"]
    for k, op in enumerate(scenario.operations):
        where = f"operation[{k}]" if len(scenario.operations) > 1 else "operation"
        if isinstance(op, Luffing) and not e_lo <= e0 + op.angle_deg <= e_hi:
            raise InputRangeError(
                f"{where}.angle_deg",
                op.angle_deg,
                f"{e_lo - e0:.1f} to {e_hi - e0:.1f} deg from the starting elevation {e0:.1f} deg",
                "luffing would take the boom outside its elevation range",
            )
        if isinstance(op, Telescoping):
            lo, hi = c["boom_length_min_m"], c["boom_length_max_m"]
            if not lo <= length + op.distance_m <= hi:
                raise InputRangeError(
                    f"{where}.distance_m",
                    op.distance_m,
                    f"{lo - length:.2f} to {hi - length:.2f} m from the boom length {length:.2f} m",
                    "telescoping would take the boom outside its length range",
                )
        if isinstance(op, Hoisting):
            rope_end = rope - op.distance_m
            if rope_end < MIN_ROPE_M:
                raise InputRangeError(
                    f"{where}.distance_m",
                    op.distance_m,
                    f"at most {rope - MIN_ROPE_M:.2f} m up (rope tip-to-load {rope:.2f} m)",
                    f"hoisting would bring the load within {MIN_ROPE_M} m of the boom tip",
                )
            height = load_height_m
            if op.distance_m < 0 and height + op.distance_m < LOAD_LOWEST_M:
                raise InputRangeError(
                    f"{where}.distance_m",
                    op.distance_m,
                    f"at least {LOAD_LOWEST_M - height:.2f} m (load centre {height:.2f} m up)",
                    "lowering would put the load on the ground",
                )
        if isinstance(op, Driving) and scenario.config.support != "tyres":
            raise InputRangeError(
                f"{where}.type", "driving", "support 'tyres'", "driving needs the crane on tyres"
            )


MIN_ROPE_M = 1.0  # two-blocking margin: load centre at least this far below the tip
LOAD_LOWEST_M = 0.5  # a suspended load's centre stays at least this high above the ground
