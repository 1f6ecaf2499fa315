"""Names and order of the generated code's inputs (from generated/layout.json), coordinates."""

from __future__ import annotations

import json
from pathlib import Path

_LAYOUT = json.loads(
    (Path(__file__).resolve().parent / "native" / "generated" / "layout.json").read_text()
)
PARAMETER_NAMES: list[str] = [p["name"] for p in _LAYOUT["parameters"]]
PARAMETER_INDEX = {name: i for i, name in enumerate(PARAMETER_NAMES)}
INPUTS_SHA256: str = _LAYOUT["inputs_sha256"]
N = int(_LAYOUT["n_coordinates"])
NY = 2 * N + 3  # q, u, dissipated energy, drive work, contact work


class Sample:
    """Columns of one output sample row (crane_write_sample in native/src/monitor.c)."""

    TIME = 0
    Q = slice(1, 1 + N)
    U = slice(1 + N, 1 + 2 * N)
    SUPPORT_FORCES = slice(1 + 2 * N, 5 + 2 * N)  # c_t,i xi_i, N
    KINETIC = 5 + 2 * N  # J
    POTENTIAL_GRAVITY = 6 + 2 * N
    POTENTIAL_ELASTIC = 7 + 2 * N
    DISSIPATED = 8 + 2 * N
    DRIVE_WORK = 9 + 2 * N
    CONTACT_WORK = 10 + 2 * N
    ROPE_FORCE = 11 + 2 * N  # N
    CONTACT_FORCE = 12 + 2 * N  # N


SAMPLE_STRIDE = 13 + 2 * N

# The paper's names, with units and plain words.
COORDINATES: list[tuple[str, str, str]] = [
    ("xi_0", "m", "ground deflection under support S0 (front-left); < 0: lifted off"),
    ("xi_1", "m", "ground deflection under support S1 (rear-left); < 0: lifted off"),
    ("xi_2", "m", "ground deflection under support S2 (rear-right); < 0: lifted off"),
    ("xi_3", "m", "ground deflection under support S3 (front-right); < 0: lifted off"),
    ("xi_4", "m", "deflection at the middle of the front transverse (outrigger) beam"),
    ("xi_5", "m", "deflection at the middle of the rear transverse (outrigger) beam"),
    ("xi_6", "m", "deflection at the middle of the longitudinal chassis beam"),
    ("xi_7", "rad", "boom tip slope parameter in the horizontal plane (tip deflection / length)"),
    ("xi_8", "rad", "boom tip slope parameter in the vertical plane (tip deflection / length)"),
    ("xi_9", "rad", "load sway angle in the luffing (vertical boom) plane, + outwards"),
    ("xi_10", "rad", "load sway angle across the luffing plane"),
    ("xi_11", "rad", "slewing angle of the slewing platform (0: boom over the rear)"),
    ("xi_12", "rad", "luffing (elevation) angle of the boom"),
    ("xi_13", "m", "rope length: boom tip to load centre"),
    ("xi_14", "rad", "slewing-bearing tilt (+ pitches the superstructure forward)"),
    ("xi_15", "m", "telescopic boom length (boom foot to tip)"),
    ("xi_16", "m", "travel of the carrier, forwards"),
    ("xi_17", "m", "lateral displacement of the carrier, to the right"),
]
SUPPORT_NAMES = ["front-left", "rear-left", "rear-right", "front-right"]
# Coordinates by name (the paper's xi_j): ground deflections, beams, boom, sway, drives.
SUPPORTS = slice(0, 4)
BOOM_HORIZONTAL, BOOM_VERTICAL = 7, 8
SWAY_IN_PLANE, SWAY_ACROSS = 9, 10
SLEW, LUFF, ROPE, BEARING, LENGTH, TRAVEL, LATERAL = 11, 12, 13, 14, 15, 16, 17
DRIVEN = (SLEW, LUFF, ROPE, LENGTH, TRAVEL, LATERAL)
ELASTIC = (0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 14)
