"""An independent rigid body on four series ground/outrigger springs, from the parameter set.

Written without the derivation: numpy only, small-angle kinematics of the paper's (12), (14),
(15) and rigid-body mechanics. The load hangs from the tip without sway (its offset from the
tip stays vertical), as in the reduced models that freeze the sway angles.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from model.configuration import GRAVITY_M_PER_S2, Configuration


@dataclass(frozen=True)
class RigidCrane:
    mass: np.ndarray  # 4 x 4 over xi_0..xi_3
    stiffness: np.ndarray
    maps: tuple[np.ndarray, np.ndarray, np.ndarray]  # heave a, pitch b, roll c: (4,) each
    points: list[tuple[float, np.ndarray]]  # (mass, position relative to O3) of rotating masses


def build(cfg: Configuration, q_static: np.ndarray, boom_points: int = 4000) -> RigidCrane:
    c, geo = cfg.crane, cfg.support_geometry()
    L1, L2, L4, L5 = geo["L1"], geo["L2"], geo["L4"], geo["L5"]
    L6 = L4 + L5
    ct = np.array(cfg.ground_stiffness_n_per_m())
    ch = np.array(cfg.support_stiffness_n_per_m())
    k = 1 + ct / ch
    r = L4 / L6
    a = np.array([k[0] / 2 * (r - 1), -k[1] / 2 * r, -k[2] / 2 * r, k[3] / 2 * (r - 1)])
    b = np.array([k[0], -k[1], -k[2], k[3]]) / (2 * L6)
    cc = np.array(
        [
            k[0] * L5 / (L1 * L6),
            k[1] * L4 / (L2 * L6),
            -k[2] * L4 / (L2 * L6),
            -k[3] * L5 / (L1 * L6),
        ]
    )
    # frame torsion: front-pair roll minus rear-pair roll, per unit xi_i
    twist = np.array([k[0] / L1, -k[1] / L2, k[2] / L2, -k[3] / L1])
    elev = q_static[12] - q_static[14]
    length, xi7, xi8, rope = q_static[15], q_static[7], q_static[8], q_static[13]
    foot = np.array([-c["boom_foot_behind_axis_m"], 0.0, c["boom_foot_height_m"]])
    axis = np.array([math.cos(elev), 0.0, math.sin(elev)])
    normal = np.array([-math.sin(elev), 0.0, math.cos(elev)])
    side = np.array([0.0, 1.0, 0.0])
    pts: list[tuple[float, np.ndarray]] = [
        (c["carrier_mass_kg"], np.array([c["carrier_cg_x_m"], 0.0, c["carrier_cg_z_m"]])),
        (
            c["superstructure_mass_kg"],
            foot + np.array([c["superstructure_cg_x_m"], 0.0, c["superstructure_cg_z_m"]]),
        ),
        (
            c["counterweight_mass_kg"],
            foot
            + np.array(
                [-c["counterweight_behind_foot_m"], 0.0, c["counterweight_height_above_foot_m"]]
            ),
        ),
    ]
    # three uniform nested sections of the retracted length, telescoped synchronously (written
    # here from the section geometry, not from the model's taper fit)
    l_min = c["boom_length_min_m"]
    e = length - l_min
    f_base = c["boom_section_mass_fraction_base"]
    f_mid = c["boom_section_mass_fraction_middle"]
    sections = [(f_base, 0.0), (f_mid, e / 2), (1.0 - f_base - f_mid, e)]
    u = (np.arange(boom_points) + 0.5) / boom_points * l_min
    s_all, dm_all = [], []
    for fraction, start in sections:
        s_all.append((start + u) / length)
        dm_all.append(np.full(boom_points, c["boom_mass_kg"] * fraction / boom_points))
    for si, mi in zip(np.concatenate(s_all), np.concatenate(dm_all), strict=True):
        pts.append(
            (float(mi), foot + si * length * axis + si**2 * length * (xi7 * side - xi8 * normal))
        )
    tip = foot + length * axis + length * (xi7 * side - xi8 * normal)
    pts.append((c["boom_head_mass_kg"], tip))
    load_mass = cfg.suspended_mass_kg

    mass = np.zeros((4, 4))
    for m, (x, y, z) in [*pts, (load_mass, tip)]:
        g_rows = np.vstack([-z * b, -z * cc, a + y * cc + x * b])
        mass += m * g_rows.T @ g_rows
    rot = np.vstack([cc, -b, np.zeros(4)])
    inertia_c = np.diag(
        [
            c["carrier_inertia_roll_kg_m2"],
            c["carrier_inertia_pitch_kg_m2"],
            c["carrier_inertia_yaw_kg_m2"],
        ]
    )
    inertia_s = np.diag(
        [
            c["superstructure_inertia_x_kg_m2"],
            c["superstructure_inertia_y_kg_m2"],
            c["superstructure_inertia_z_kg_m2"],
        ]
    )
    mass += rot.T @ (inertia_c + inertia_s) @ rot
    mass += np.diag(c["outrigger_mass_kg"] * k**2)
    moment_z = sum(m * p[2] for m, p in pts) + load_mass * tip[2]
    stiffness = (
        np.diag(ct * k)
        + c["chassis_torsion_stiffness_n_m_per_rad"] * np.outer(twist, twist)
        - GRAVITY_M_PER_S2 * moment_z * (np.outer(b, b) + np.outer(cc, cc))
    )
    del rope
    return RigidCrane(mass, stiffness, (a, b, cc), [*pts, (load_mass, tip)])


def natural_frequencies_hz(crane: RigidCrane) -> np.ndarray:
    eig = np.linalg.eigvals(np.linalg.solve(crane.mass, crane.stiffness)).real
    return np.sort(np.sqrt(eig)) / (2 * math.pi)


def support_forces_n(cfg: Configuration, q_static: np.ndarray, slew_rad: float) -> np.ndarray:
    """Static support forces c_t,i xi_i of the rigid crane from its generalized gravity forces.

    Equilibrium: (diag(c_t,i k_i) + k_tor t t^T) xi = Q, the frame's torsion t . xi being the
    front-pair roll minus the rear-pair roll, Q_i = -sum m g dz/dxi_i, where the height of a
    point at rho (frame 3) is z = R2z + [sin t0, cos t0 sin t1, cos t0 cos t1] . rho for the
    chassis rotation Ry(-t0) Rx(t1) of (13)-(15) (exact form); outriggers: z = h - k_i xi_i.
    """
    crane = build(cfg, q_static)
    a, b, cc = crane.maps
    geo = cfg.support_geometry()
    L4, L6 = geo["L4"], geo["L4"] + geo["L5"]
    t0 = (
        float(b @ q_static[:4])
        + (q_static[4] - q_static[5]) / L6
        + (8 * L4 / L6**2 - 4 / L6) * q_static[6]
    )
    t1 = float(cc @ q_static[:4])
    turn = np.array(
        [
            [math.cos(slew_rad), -math.sin(slew_rad), 0],
            [math.sin(slew_rad), math.cos(slew_rad), 0],
            [0, 0, 1],
        ]
    )
    q_gen = np.zeros(4)
    for index, (m, pos) in enumerate(crane.points):
        x, y, z = pos if index == 0 else turn @ pos  # the carrier does not slew
        dz_dt0 = (
            math.cos(t0) * x - math.sin(t0) * math.sin(t1) * y - math.sin(t0) * math.cos(t1) * z
        )
        dz_dt1 = math.cos(t0) * math.cos(t1) * y - math.cos(t0) * math.sin(t1) * z
        q_gen += -m * GRAVITY_M_PER_S2 * (a + dz_dt0 * b + dz_dt1 * cc)
    k = 1 + np.array(cfg.ground_stiffness_n_per_m()) / np.array(cfg.support_stiffness_n_per_m())
    q_gen += cfg.crane["outrigger_mass_kg"] * GRAVITY_M_PER_S2 * k
    ct = np.array(cfg.ground_stiffness_n_per_m())
    twist = np.array([k[0] / geo["L1"], -k[1] / geo["L2"], k[2] / geo["L2"], -k[3] / geo["L1"]])
    elastic = np.diag(ct * k) + cfg.crane["chassis_torsion_stiffness_n_m_per_rad"] * np.outer(
        twist, twist
    )
    return np.asarray(ct * np.linalg.solve(elastic, q_gen))
