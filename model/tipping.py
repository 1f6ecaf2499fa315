"""Static tipping of the crane as a rigid body about the edges of its support rectangle."""

from __future__ import annotations

import math

import numpy as np

from model.configuration import GRAVITY_M_PER_S2, Configuration


def support_polygon(cfg: Configuration) -> np.ndarray:
    """Support points (x, y) in frame 2 at rest, S0..S3, m."""
    g = cfg.support_geometry()
    return np.array(
        [
            [-g["L4"], -g["L1"] / 2],
            [g["L5"], -g["L2"] / 2],
            [g["L5"], g["L2"] / 2],
            [-g["L4"], g["L1"] / 2],
        ]
    )


def static_tipping(
    cfg: Configuration, radius_m: float, angles_deg: np.ndarray, forces_unloaded_n: np.ndarray
) -> tuple[float, float]:
    """(tipping load kg, slew deg): rigid-body statics about each edge of the support rectangle.

    The crane's weight and centre of gravity (hook block included) come from the static support
    forces without load (forces_unloaded_n, N: one row of four per slew angle, angles_deg); the
    load hangs at the radius in the slewing direction.
    """
    corners = support_polygon(cfg)
    centre = corners.mean(axis=0)
    best = (math.inf, float(angles_deg[0]))
    for angle, forces in zip(angles_deg, forces_unloaded_n, strict=True):
        weight = float(forces.sum())
        cg = (forces[:, None] * corners).sum(axis=0) / weight
        a = math.radians(float(angle))
        hook = np.array([radius_m * math.cos(a), radius_m * math.sin(a)])
        for k in range(4):
            p0, p1 = corners[k], corners[(k + 1) % 4]
            edge = p1 - p0
            outward = np.array([edge[1], -edge[0]]) / np.linalg.norm(edge)
            if outward @ (centre - p0) > 0:
                outward = -outward
            arm_load = outward @ (hook - p0)
            arm_crane = -(outward @ (cg - p0))
            if arm_load > 0 and arm_crane > 0:
                m = weight * arm_crane / arm_load / GRAVITY_M_PER_S2
                if m < best[0]:
                    best = (m, float(angle))
    return best


__all__ = ["static_tipping", "support_polygon"]
