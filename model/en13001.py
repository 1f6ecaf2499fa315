"""The dynamic factor of hoisting, phi_2, of EN 13001-2 (its floor under the simulated one)."""

from __future__ import annotations

from model.configuration import Configuration
from model.operations import Hoisting, Operation

EN13001_HC = {"HC1": (1.05, 0.17), "HC2": (1.10, 0.34), "HC3": (1.15, 0.51), "HC4": (1.20, 0.68)}


def hoisting_factor_en13001(
    cfg: Configuration, operations: tuple[Operation, ...], hc: str = "HC2"
) -> float | None:
    """phi_2 of EN 13001-2 for the hoisting speed of the operation (None without hoisting)."""
    hoists = [op for op in operations if isinstance(op, Hoisting)]
    if not hoists:
        return None
    speed = hoists[0].speed_m_per_s
    if speed is None:
        speed = cfg.crane["hoisting_speed_default_m_per_s"]
    return phi_2_en13001(hc, speed)


def phi_2_en13001(hc: str, hoisting_speed_m_per_s: float) -> float:
    """EN 13001-2 phi_2 = phi_2,min + beta_2 v_h of hoisting class hc."""
    phi_min, beta = EN13001_HC[hc]
    return phi_min + beta * hoisting_speed_m_per_s


__all__ = ["EN13001_HC", "hoisting_factor_en13001", "phi_2_en13001"]
