"""The paper's kinematic chain, eqs (5)-(26), built recursively in the sloped-ground frame 2.

Every frame carries its rotation A (to frame 2), its angular-velocity Jacobian W (omega = W u) and
the velocity-product part of its angular acceleration; every point carries its position, its
velocity Jacobian J (v = J u) and the velocity-product part of its acceleration. Building these
by the rigid-body formulas (a = a_o + alpha x r + omega x (omega x r) + 2 omega x r' + r'') instead
of differentiating the composed expressions keeps the derivation fast.

All positions are in frame 2 (the ground frame tilted by the slope alpha_1, alpha_2, eqs (6)-(7));
the constant rotation A02 = A01 A12 does not change kinetic energy, and gravity is supplied as a
vector in frame 2 (runtime parameters g_x2, g_y2, g_z2). x points to the rear of the carrier,
y to the right, z up.

Departures from the paper (recorded in docs/model.md):
- (13) A23, the first-order rotation by theta_0, theta_1, is used in its exact form
  Ry(-theta_0) Rx(theta_1); it agrees to first order and keeps every frame orthogonal, so that
  rigid-body kinetic energy is well defined and energy is conserved exactly.
- The bearing tilt xi_14 rotates the whole superstructure about the y axis through O4 (frame
  "4b" = A04 Ry(xi_14)), as (18) and (19) do for the boom and the counterweight K.
- (21)-(25): every boom point, the tip included, follows the deflection lines (21)-(22) directly;
  (23)-(25) are their first-order tip frame and are not needed.
- (26): the load's angles are Cardan angles about the vertical of frame 2 in a frame turned by the
  slewing angle (xi_9 in the luffing plane, xi_10 across it), singular only for a horizontal rope,
  instead of spherical angles in the boom-tip frame (singular when the rope lines up with z_7).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from model.derivation.symbols import N_COORDINATES, P, q, u

_E = {"x": sp.Matrix([1, 0, 0]), "y": sp.Matrix([0, 1, 0]), "z": sp.Matrix([0, 0, 1])}


def rotation(axis: str, a: sp.Expr) -> sp.Matrix:
    c, s = sp.cos(a), sp.sin(a)
    if axis == "x":
        return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def time_derivative(expr: sp.Expr) -> sp.Expr:
    """d/dt of an expression in q (chain rule with u = dq/dt)."""
    return sum((sp.diff(expr, q[i]) * u[i] for i in range(len(q))), sp.Integer(0))


def skew(v: sp.Matrix) -> sp.Matrix:
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


@dataclass(frozen=True)
class Frame:
    rot: sp.Matrix  # A: frame -> frame 2
    w: sp.Matrix  # 3 x 18, omega (frame-2 components) = w u
    alpha_bias: sp.Matrix  # angular acceleration minus its w u' part

    @property
    def omega(self) -> sp.Matrix:
        return self.w * u


@dataclass(frozen=True)
class Point:
    r: sp.Matrix
    jac: sp.Matrix  # 3 x 18, v = jac u
    a_bias: sp.Matrix  # acceleration minus its jac u' part


GROUND = Frame(sp.eye(3), sp.zeros(3, N_COORDINATES), sp.zeros(3, 1))
ORIGIN = Point(sp.zeros(3, 1), sp.zeros(3, N_COORDINATES), sp.zeros(3, 1))


def rotate(parent: Frame, axis: str, angle: sp.Expr) -> Frame:
    """Child frame = parent rotated about its own axis by angle(q) (angle linear in q)."""
    grad = sp.Matrix([[sp.diff(angle, qi) for qi in q]])
    axis2 = parent.rot * _E[axis]
    rate = (grad * u)[0]
    return Frame(
        rot=parent.rot * rotation(axis, angle),
        w=parent.w + axis2 * grad,
        alpha_bias=parent.alpha_bias + parent.omega.cross(axis2 * rate),
    )


def attach(origin: Point, frame: Frame, local: sp.Matrix) -> Point:
    """Point origin + A c(q), c given in the frame's coordinates."""
    ac = frame.rot * local
    dc = local.jacobian(q)
    c_rate = dc * u
    c_bias = c_rate.jacobian(q) * u
    omega = frame.omega
    return Point(
        r=origin.r + ac,
        jac=origin.jac - skew(ac) * frame.w + frame.rot * dc,
        a_bias=origin.a_bias
        + frame.alpha_bias.cross(ac)
        + omega.cross(omega.cross(ac))
        + 2 * omega.cross(frame.rot * c_rate)
        + frame.rot * c_bias,
    )


def add(a: Point, b: Point) -> Point:
    return Point(a.r + b.r, a.jac + b.jac, a.a_bias + b.a_bias)


@dataclass(frozen=True)
class Kinematics:
    k: list[sp.Expr]  # k_i = 1 + c_t,i / c_h,i
    theta0: sp.Expr
    theta1: sp.Expr
    twist: sp.Expr  # roll of the front pair minus roll of the rear pair (frame torsion), rad
    supports: list[Point]  # S0..S3, eqs (8)-(11)
    o3: Point  # eq (12)
    carrier: Frame  # frame 3
    carrier_cg: Point
    o4: Point  # boom-foot pivot, eq (16)
    superstructure: Frame  # frame 4b
    superstructure_cg: Point
    counterweight: Point  # K, eq (19)
    boom: Frame  # frame 5, eq (18)
    boom_parts: list[Point]  # boom point at material fraction s: o4 + s p1 + s^2 p2
    tip: Point
    load: Point  # eq (26), Cardan form


def build() -> Kinematics:
    L1, L2, L4, L5 = P["L1"], P["L2"], P["L4"], P["L5"]
    L6 = L4 + L5  # longitudinal support base; (12) interpolates linearly between the pairs
    h, L7, L8, L9, L12, L13 = P["h"], P["L7"], P["L8"], P["L9"], P["L12"], P["L13"]
    xi = q
    k = [1 + P[f"c_t{i}"] / P[f"c_h{i}"] for i in range(4)]

    # (8)-(11): S0 front-left, S1 rear-left, S2 rear-right, S3 front-right.
    support_xyz = [(-L4, -L1 / 2), (L5, -L2 / 2), (L5, L2 / 2), (-L4, L1 / 2)]
    supports = [
        attach(ORIGIN, GROUND, sp.Matrix([x - xi[16], y + xi[17], h - k[i] * xi[i]]))
        for i, (x, y) in enumerate(support_xyz)
    ]
    # (12)
    r = L4 / L6
    r2z = (
        k[0] / 2 * (r - 1) * xi[0]
        - k[1] / 2 * r * xi[1]
        - k[2] / 2 * r * xi[2]
        + k[3] / 2 * (r - 1) * xi[3]
        + (r - 1) * xi[4]
        - r * xi[5]
        + 4 * r * (r - 1) * xi[6]
        + h
        + L7
    )
    o3 = attach(ORIGIN, GROUND, sp.Matrix([-xi[16], xi[17], r2z]))
    # (14)-(15)
    theta0 = (
        k[0] / (2 * L6) * xi[0]
        - k[1] / (2 * L6) * xi[1]
        - k[2] / (2 * L6) * xi[2]
        + k[3] / (2 * L6) * xi[3]
        + (xi[4] - xi[5]) / L6
        + (8 * L4 / L6**2 - 4 / L6) * xi[6]
    )
    theta1 = (
        k[0] * L5 / (L1 * L6) * xi[0]
        + k[1] * L4 / (L2 * L6) * xi[1]
        - k[2] * L4 / (L2 * L6) * xi[2]
        - k[3] * L5 / (L1 * L6) * xi[3]
    )
    # (13), exact form.
    carrier = rotate(rotate(GROUND, "y", -theta0), "x", theta1)
    carrier_cg = attach(o3, carrier, sp.Matrix([P["x_c"], 0, P["z_c"]]))
    # (16)-(17)
    platform = rotate(carrier, "z", xi[11])
    o4 = attach(o3, platform, sp.Matrix([-L8, 0, L9]))
    superstructure = rotate(platform, "y", xi[14])
    superstructure_cg = attach(o4, superstructure, sp.Matrix([P["x_s"], 0, P["z_s"]]))
    # (19)
    counterweight = attach(o4, superstructure, sp.Matrix([-L13, 0, L12]))
    # (18): elevation xi_12 - xi_14.
    boom = rotate(superstructure, "y", -xi[12])
    length = xi[15]
    p1 = attach(ORIGIN, boom, sp.Matrix([length, 0, 0]))
    p2 = attach(ORIGIN, boom, sp.Matrix([0, xi[7] * length, -xi[8] * length]))
    tip = add(add(o4, p1), p2)
    # (26), Cardan form.
    sway = rotate(GROUND, "z", xi[11])
    direction = sp.Matrix(
        [sp.sin(xi[9]) * sp.cos(xi[10]), sp.sin(xi[10]), -sp.cos(xi[9]) * sp.cos(xi[10])]
    )
    load = attach(tip, sway, xi[13] * direction)
    # Frame torsion: the front pair's roll minus the rear pair's (support heights h - k_i xi_i).
    twist = (k[0] * xi[0] - k[3] * xi[3]) / L1 - (k[1] * xi[1] - k[2] * xi[2]) / L2
    return Kinematics(
        k=k,
        theta0=theta0,
        theta1=theta1,
        twist=twist,
        supports=supports,
        o3=o3,
        carrier=carrier,
        carrier_cg=carrier_cg,
        o4=o4,
        superstructure=superstructure,
        superstructure_cg=superstructure_cg,
        counterweight=counterweight,
        boom=boom,
        boom_parts=[o4, p1, p2],
        tip=tip,
        load=load,
    )
