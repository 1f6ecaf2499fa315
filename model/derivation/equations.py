"""Energies (27)-(29), generalized forces and the equations of motion M(q, p) q'' = f(q, q', p).

Lagrange's equations of the second kind (1) are assembled in the equivalent Kane/TMT form: the
kinetic energy is a sum over mass points and rigid-body rotations whose velocities are linear in
u = q', so

    M = sum m J^T J + sum W^T I W,
    f = sum J^T m (g - a_bias) - sum W^T (I alpha_bias + omega x I omega) - dV_el/dq - dPhi/du,

with a_bias, alpha_bias the velocity-product parts of the accelerations. This equals (1) and
avoids differentiating M (what makes sympy's LagrangesMethod slow). Gravity's generalized force
is sum J^T m g, so V_gravity = -sum m g.r never has to be differentiated.

Drive forces Q_11, Q_12, Q_13 (rope), Q_15, Q_16, Q_17 and the contact of a load resting on the
ground are NOT in f: the hand-written C integrator adds them, because they follow operation
profiles given at run time (docs/model.md, "Drives").
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from model.derivation.kinematics import Frame, Kinematics, Point, build, time_derivative
from model.derivation.symbols import N_COORDINATES, P, q, u

N = N_COORDINATES


@dataclass(frozen=True)
class Equations:
    mass_matrix: sp.Matrix  # 18 x 18, symmetric
    forcing: sp.Matrix  # 18
    potential_gravity: sp.Expr
    potential_elastic: sp.Expr
    dissipation_power: sp.Expr  # 2 Phi: rate of energy dissipated by the dampers of (29)
    kin: Kinematics


def boom_mass_moments() -> list[sp.Expr]:
    """mu_k = integral of s^k dm over the boom, s = material fraction of the length in [0, 1].

    Mass per length ~ (1 - gamma s), normalised to m_boom.
    """
    gamma, m_boom = P["gamma_boom"], P["m_boom"]
    norm = 1 - gamma / 2
    return [m_boom * (sp.Rational(1, k + 1) - gamma / (k + 2)) / norm for k in range(5)]


def derive() -> Equations:
    kin = build()
    g = sp.Matrix([P["g_x2"], P["g_y2"], P["g_z2"]])
    mass = sp.zeros(N, N)
    force = sp.zeros(N, 1)
    v_grav = sp.Integer(0)

    def add_point(m: sp.Expr, pt: Point) -> None:
        nonlocal mass, force, v_grav
        mass += m * pt.jac.T * pt.jac
        force += pt.jac.T * (m * (g - pt.a_bias))
        v_grav += -m * (g.T * pt.r)[0]

    def add_rotation(frame: Frame, inertia_body: sp.Matrix) -> None:
        nonlocal mass, force
        inertia = frame.rot * inertia_body * frame.rot.T
        omega = frame.omega
        mass += frame.w.T * inertia * frame.w
        force -= frame.w.T * (inertia * frame.alpha_bias + omega.cross(inertia * omega))

    # Carrier (E_k1, E_k2: chassis with driver's cab and travel drive), rigid with frame 3.
    add_point(P["m_c"], kin.carrier_cg)
    add_rotation(kin.carrier, sp.diag(P["I_cx"], P["I_cy"], P["I_cz"]))
    for support in kin.supports:
        add_point(P["m_o"], support)
    # Superstructure (E_k3: platform, operator's cab, crane power unit); counterweight (E_k4).
    add_point(P["m_s"], kin.superstructure_cg)
    add_rotation(kin.superstructure, sp.diag(P["I_sx"], P["I_sy"], P["I_sz"]))
    add_point(P["m_cw"], kin.counterweight)
    # Telescopic boom (E_k5): points o4 + s p1 + s^2 p2 with mass moments mu_k.
    mu = boom_mass_moments()
    parts = kin.boom_parts
    for a in range(3):
        for b in range(3):
            mass += mu[a + b] * parts[a].jac.T * parts[b].jac
            force -= mu[a + b] * parts[a].jac.T * parts[b].a_bias
        force += parts[a].jac.T * (mu[a] * g)
        v_grav += -mu[a] * (g.T * parts[a].r)[0]
    add_point(P["m_head"], kin.tip)
    # Load with the hook block (E_k6, E_p8).
    add_point(P["m_load"], kin.load)
    # Chassis beams: modal masses of the deflections relative to frame 3.
    for j in (4, 5, 6):
        mass[j, j] += P[f"m_b{j}"]

    # E_p1 outriggers and ground (series springs): 1/2 c_t k xi^2; E_p2 chassis beams;
    # E_p4 bearing; E_p7 boom bending with the cantilever tip stiffness 3 EI / L^3.
    v_el = sum((P[f"c_t{i}"] * kin.k[i] * q[i] ** 2 / 2 for i in range(4)), sp.Integer(0))
    v_el += sum((P[f"k_b{j}"] * q[j] ** 2 / 2 for j in (4, 5, 6)), sp.Integer(0))
    # Frame torsion (an addition to the paper's E_p2): twist = front-pair roll - rear-pair roll;
    # levelling on the jacks can leave the frame twisted by -tau_0 when the pads are level.
    twist = kin.twist
    v_el += P["k_tor"] * (twist - P["tau_0"]) ** 2 / 2
    v_el += P["c_b"] * q[14] ** 2 / 2
    v_el += sp.Rational(3, 2) * (P["EI_v"] * q[8] ** 2 + P["EI_h"] * q[7] ** 2) / q[15]

    # Phi (29): ground, chassis, bearing, boom (stiffness-proportional); the luffing cylinder's
    # damping belongs to the luffing drive (C).
    phi = sum((P[f"b_t{i}"] * u[i] ** 2 / 2 for i in range(4)), sp.Integer(0))
    phi += sum((P[f"d_b{j}"] * u[j] ** 2 / 2 for j in (4, 5, 6)), sp.Integer(0))
    phi += P["d_tor"] * time_derivative(twist) ** 2 / 2
    phi += P["d_b"] * u[14] ** 2 / 2
    phi += (
        sp.Rational(3, 2) * P["beta_boom"] * (P["EI_v"] * u[8] ** 2 + P["EI_h"] * u[7] ** 2) / q[15]
    )

    force -= sp.Matrix([sp.diff(v_el, qi) for qi in q])
    force -= sp.Matrix([sp.diff(phi, ui) for ui in u])
    return Equations(
        mass_matrix=mass,
        forcing=force,
        potential_gravity=v_grav,
        potential_elastic=v_el,
        dissipation_power=2 * phi,
        kin=kin,
    )
