"""The drives of one simulation: servos following the operation's profiles, the elastic rope
and winch, the load-ground contact (the C Drive[18] and LoadContact the simulator reads).

Speed profiles are model/operations.py's; the drive law (hold + stiffness x (reference - xi) +
damping x (reference' - xi'), a rope that cannot push) is evaluated in native/src/drives.c;
linearisations use rope_stiffness_n_per_m from here. A drive with drive_law "engine"
(model/engine.py) is a servo in every model variant: before its start and on the brake after its
release it holds like the others; in between its force is the motor characteristic minus friction.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from model.configuration import GRAVITY_M_PER_S2, Configuration
from model.engine import FRICTION_SPEED_FRACTION
from model.evaluate import mass_forcing, points
from model.layout import LENGTH, LUFF, ROPE, SLEW, TRAVEL, N
from model.native.loader import FFI
from model.operations import Profile, load_on_ground, profiles
from model.statics import StaticState
from model.types import Scenario
from model.variants import MODE_SERVO, get_variant

CONTACT_FREQUENCY_HZ = 15.0  # load-ground contact: stiffness m (2 pi f)^2, damping ratio 0.7


def rope_stiffness_n_per_m(drive: object, rope_m: float) -> float:
    """Axial stiffness of the rope at xi_13 = rope_m: falls^2 E A / (falls xi_13 + L_extra)."""
    d = drive
    return float(d.stiffness / (d.rope_falls * rope_m + d.rope_extra_m))  # type: ignore[attr-defined]


def _drive_stiffness(cfg: Configuration, j: int, boom_length_m: float) -> float:
    c = cfg.crane
    if j == SLEW:
        return c["slewing_drive_stiffness_n_m_per_rad"]
    if j == LUFF:
        return c["luffing_drive_stiffness_n_m_per_rad"]
    if j == LENGTH:
        return c["telescoping_drive_stiffness_n_per_m"]
    if cfg.support == "outriggers":
        return c["outrigger_horizontal_stiffness_n_per_m"]
    return (
        c["travel_drive_stiffness_n_per_m"] if j == TRAVEL else c["tyre_lateral_stiffness_n_per_m"]
    )


def build_drives(scenario: Scenario, st: StaticState, p: np.ndarray) -> tuple[object, object]:
    """The C Drive[18] array and the LoadContact for this scenario."""
    cfg, c = scenario.config, scenario.config.crane
    variant = get_variant(scenario.variant)
    modes = variant.modes()
    profs = {pr.coordinate: pr for pr in profiles(scenario.operations, c)}
    drives = FFI.new("Drive[18]")
    mass, _ = mass_forcing(st.q, np.zeros(N), p)
    zeta = c["drive_damping_ratio"] if cfg.damping else 0.0
    hoist = load_on_ground(scenario.operations)
    for j, pr in profs.items():
        if pr.engine is not None:
            modes[j] = MODE_SERVO  # the characteristic drives the dynamics: never rigid
    for j in range(N):
        d = drives[j]
        d.mode = modes[j]
        d.start = st.q[j]
        d.t_acc = d.t_dec = 1.0
        if j in profs:
            pr = profs[j]
            d.travel, d.v_max, d.t_acc, d.t_dec, d.t0 = (
                pr.travel,
                pr.speed,
                pr.ramp_s,
                pr.ramp_s if pr.stop_ramp_s is None else pr.stop_ramp_s,
                pr.start_s,
            )
        if modes[j] != MODE_SERVO:
            continue
        if j == ROPE:
            falls = c["rope_falls"]
            d.rope, d.unilateral = 1, 1
            d.rope_falls = falls
            d.rope_extra_m = c["rope_extra_length_m"] + scenario.boom_length_m
            d.stiffness = falls * falls * c["rope_axial_stiffness_n"]
            k = rope_stiffness_n_per_m(d, float(st.q[ROPE]))
            d.start = st.q[ROPE] - st.rope_tension_n / k
            if hoist is not None:
                d.start = st.q[ROPE] + hoist.slack_m
            d.damping = 2 * zeta * math.sqrt(k * max(cfg.suspended_mass_kg, 1.0))
        else:
            d.stiffness = _drive_stiffness(cfg, j, scenario.boom_length_m)
            d.hold = st.hold[j]
            d.damping = 2 * zeta * math.sqrt(d.stiffness * mass[j, j])
        if j in profs and profs[j].engine is not None:
            _engine(d, profs[j], float(st.q[j]))
    contact = FFI.new("LoadContact *")
    if hoist is not None:
        m = cfg.suspended_mass_kg
        k_c = m * (2 * math.pi * CONTACT_FREQUENCY_HZ) ** 2
        contact.active = 1
        contact.stiffness = k_c
        contact.damping = 2 * 0.7 * math.sqrt(k_c * m)
        contact.friction_damping = 2 * math.sqrt(k_c * m)
        contact.z_ground = points(st.q, p)["load"][2] + m * GRAVITY_M_PER_S2 / k_c
    return drives, contact


def _engine(d: Any, pr: Profile, q_static: float) -> None:
    """Fill the engine-law fields of a servo drive (native/src/simulator.h, Drive.engine)."""
    e = pr.engine
    assert e is not None
    d.engine = 1
    d.stall, d.no_load_speed, d.friction = e.stall, e.no_load_speed, e.friction
    d.friction_speed = FRICTION_SPEED_FRACTION * e.no_load_speed
    # the force at zero motor torque and speed is the static hold (the rope: minus its tension)
    d.base = d.hold
    if d.rope:
        d.base = rope_stiffness_n_per_m(d, q_static) * (d.start - q_static)
    d.t_startup = e.startup_s
    d.t_latest = pr.start_s + e.latest_s
    d.late_fails = int(e.late_fails)
    d.t_dec = e.brake_s
    d.target = q_static + pr.travel
