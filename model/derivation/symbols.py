"""Symbols of the derivation: the paper's 18 generalized coordinates and the runtime parameters.

Build-time only (imports sympy). The ORDER of ``PARAMETERS`` is the layout of the runtime
parameter vector ``p`` of the generated C code; it is exported to ``layout.json`` so that the
runtime (which never imports sympy) builds ``p`` by name.
"""

from __future__ import annotations

import sympy as sp

N_COORDINATES = 18

# xi_i: generalized coordinates, u_i = d(xi_i)/dt.
q = sp.Matrix(sp.symbols(f"xi0:{N_COORDINATES}", real=True))
u = sp.Matrix(sp.symbols(f"u0:{N_COORDINATES}", real=True))

# (name, unit, meaning). Names are the C identifiers; units are SI.
PARAMETERS: list[tuple[str, str, str]] = [
    ("g_x2", "m/s^2", "gravity vector, x component in the sloped-ground frame 2"),
    ("g_y2", "m/s^2", "gravity vector, y component in frame 2"),
    ("g_z2", "m/s^2", "gravity vector, z component in frame 2 (negative)"),
    *[
        (f"c_t{i}", "N/m", f"ground stiffness under support S{i} (c_p x pad area)")
        for i in range(4)
    ],
    *[(f"c_h{i}", "N/m", f"outrigger (or tyre) stiffness of support S{i}") for i in range(4)],
    *[(f"b_t{i}", "N s/m", f"ground damping under support S{i}") for i in range(4)],
    ("L1", "m", "transverse distance of supports S0, S3 (front pair)"),
    ("L2", "m", "transverse distance of supports S1, S2 (rear pair)"),
    ("L4", "m", "longitudinal distance slewing axis - front supports S0, S3"),
    ("L5", "m", "longitudinal distance slewing axis - rear supports S1, S2"),
    ("h", "m", "height of the outrigger-chassis connection points S_i above the ground"),
    ("L7", "m", "height of O3 (slewing-ring reference on the chassis) above the S_i level"),
    ("L8", "m", "distance of the boom-foot pivot O4 behind the slewing axis"),
    ("L9", "m", "height of the boom-foot pivot O4 above O3"),
    ("L12", "m", "height of the counterweight centre K above O4 (negative: below)"),
    ("L13", "m", "distance of the counterweight centre K behind O4"),
    ("m_c", "kg", "carrier mass (chassis, axles, engine, driver's cab, outrigger boxes)"),
    ("x_c", "m", "carrier centre of mass, x in frame 3 (positive towards the rear)"),
    ("z_c", "m", "carrier centre of mass, z in frame 3 (negative: below O3)"),
    ("I_cx", "kg m^2", "carrier moment of inertia about its centre, roll axis"),
    ("I_cy", "kg m^2", "carrier moment of inertia about its centre, pitch axis"),
    ("I_cz", "kg m^2", "carrier moment of inertia about its centre, yaw axis"),
    ("m_o", "kg", "mass of one outrigger, lumped at its connection point S_i"),
    ("m_b4", "kg", "modal mass of the front transverse beam deflection xi_4"),
    ("m_b5", "kg", "modal mass of the rear transverse beam deflection xi_5"),
    ("m_b6", "kg", "modal mass of the longitudinal chassis beam deflection xi_6"),
    ("k_b4", "N/m", "midspan stiffness of the front transverse beam"),
    ("k_b5", "N/m", "midspan stiffness of the rear transverse beam"),
    ("k_b6", "N/m", "midspan stiffness of the longitudinal chassis beam"),
    ("d_b4", "N s/m", "damping of xi_4"),
    ("d_b5", "N s/m", "damping of xi_5"),
    ("d_b6", "N s/m", "damping of xi_6"),
    ("k_tor", "N m/rad", "torsional stiffness of the carrier frame between the support pairs"),
    ("d_tor", "N m s/rad", "torsional damping of the carrier frame"),
    (
        "tau_0",
        "rad",
        "frame twist at which the torsion spring is unstressed: the preload left by levelling",
    ),
    (
        "m_s",
        "kg",
        "superstructure mass (slewing platform, operator's cab, crane power unit, winch)",
    ),
    ("x_s", "m", "superstructure centre of mass, x in frame 4b relative to O4"),
    ("z_s", "m", "superstructure centre of mass, z in frame 4b relative to O4"),
    ("I_sx", "kg m^2", "superstructure moment of inertia about its centre, x4b"),
    ("I_sy", "kg m^2", "superstructure moment of inertia about its centre, y4b"),
    ("I_sz", "kg m^2", "superstructure moment of inertia about its centre, z4b"),
    ("m_cw", "kg", "counterweight mass, lumped at K"),
    ("c_b", "N m/rad", "tilting stiffness of the slewing bearing (xi_14)"),
    ("d_b", "N m s/rad", "tilting damping of the slewing bearing"),
    ("m_boom", "kg", "telescopic boom mass without the head"),
    ("gamma_boom", "1", "taper of the boom's mass per length: mu(s) ~ 1 - gamma s, s in [0,1]"),
    ("m_head", "kg", "boom head (sheaves) mass at the tip"),
    ("EI_v", "N m^2", "equivalent bending stiffness of the boom in the luffing plane"),
    ("EI_h", "N m^2", "equivalent bending stiffness of the boom in the slewing plane"),
    ("beta_boom", "s", "stiffness-proportional damping coefficient of boom bending"),
    ("m_load", "kg", "suspended mass: load plus hook block (zero while the load rests on ground)"),
]
PARAMETER_NAMES = [name for name, _, _ in PARAMETERS]
P = {name: sp.Symbol(name, real=True) for name in PARAMETER_NAMES}
p_vector = sp.Matrix([P[name] for name in PARAMETER_NAMES])
