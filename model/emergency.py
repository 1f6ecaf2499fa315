"""Emergency stops: the brake stops a drive at any moment of its motion (issue 8).

An emergency stop at ``at_s`` (from the operation's start) keeps the reference motion up to that
moment and then decelerates it to rest within ``ramp_s`` (the brake's stopping time), as a hard
trapezoid whose deceleration is v(at_s) / ramp_s. With ``at_s`` None the search looks for the
worst moment (model/search.py): the stop candidates are the end of the acceleration (full speed
first reached), the moment the slew passes the statically worst slew angle, and the middle of the
constant-speed phase; the answer is the minimum over them and the motion without a stop.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Protocol, TypeVar


class _Trapezoid(Protocol):
    """What a drive profile (model.operations.Profile) offers: travel at speed with ramps."""

    @property
    def travel(self) -> float: ...
    @property
    def speed(self) -> float: ...
    @property
    def ramp_s(self) -> float: ...


Profile = TypeVar("Profile", bound=_Trapezoid)

STOP_RAMP_DEFAULT_S = 0.2  # a spring-applied slewing or luffing brake (estimate)
STOP_RAMP_RANGE_S = (0.05, 5.0)  # brake times the model accepts (model.bounds.STOP_RAMP_S)


@dataclass(frozen=True)
class EmergencyStop:
    """Brake the drive at at_s s after the operation starts (None: at the worst moment)."""

    at_s: float | None = None
    ramp_s: float = STOP_RAMP_DEFAULT_S


def _phases(p: _Trapezoid) -> tuple[float, float, float]:
    """(peak speed, acceleration time, constant-speed time) of a trapezoidal profile."""
    dist, v, ramp = abs(p.travel), p.speed, p.ramp_s
    if v * ramp > dist:  # triangular: the speed is never reached
        peak = math.sqrt(dist * v / ramp)
        return peak, peak * ramp / v, 0.0
    return v, ramp, (dist - v * ramp) / v


def state_at(p: _Trapezoid, tau_s: float) -> tuple[float, float]:
    """(distance covered, speed) of a trapezoidal profile tau_s after its start (abs units)."""
    peak, t_acc, t_cruise = _phases(p)
    a = peak / t_acc
    if tau_s <= t_acc:
        return 0.5 * a * tau_s * tau_s, a * tau_s
    if tau_s <= t_acc + t_cruise:
        return 0.5 * peak * t_acc + peak * (tau_s - t_acc), peak
    s = min(tau_s - t_acc - t_cruise, t_acc)
    return 0.5 * peak * t_acc + peak * t_cruise + peak * s - 0.5 * a * s * s, peak - a * s


def stopped(p: Profile, stop: EmergencyStop) -> Profile:
    """The profile braked at stop.at_s: up to then unchanged, then to rest in stop.ramp_s.

    A stop asked for during the normal deceleration is applied at its start, from full speed
    (harsher than the real stop: on the safe side)."""
    assert stop.at_s is not None
    _, t_acc, t_cruise = _phases(p)
    at = min(stop.at_s, t_acc + t_cruise)
    if at <= 0.0:
        return p
    covered, speed = state_at(p, at)
    travel = covered + 0.5 * speed * stop.ramp_s
    # accelerating: the same acceleration over `at`; else the original ramp up to full speed
    ramp = at if at < t_acc else t_acc
    changed: Any = replace(
        p,  # type: ignore[type-var]
        travel=math.copysign(travel, p.travel),
        speed=speed,
        ramp_s=ramp,
        stop_ramp_s=stop.ramp_s,
    )
    return changed  # type: ignore[no-any-return]


def stop_candidates_s(p: _Trapezoid, worst_travel: float | None) -> list[float]:
    """Moments (s from the operation's start) worth braking at; worst_travel (abs units) is
    where along the travel the static margin is least (None: not known)."""
    dist = abs(p.travel)
    _, full, cruise = _phases(p)
    out = {round(full, 3), round(full + 0.5 * cruise, 3)}
    if worst_travel is not None and 0.0 < worst_travel < dist:
        # brake so that the stop ends where the margin is least (the sway then peaks there)
        lo, hi = 0.0, full + cruise
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            covered, speed = state_at(p, mid)
            if covered + 0.5 * speed * STOP_RAMP_DEFAULT_S < worst_travel:
                lo = mid
            else:
                hi = mid
        out.add(round(lo, 3))
    return sorted(t for t in out if t > 0.0)
