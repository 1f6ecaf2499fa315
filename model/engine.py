"""The paper's drive law as an operation option (issue 8): Q_j = M_p(xi_j') - M_mu(xi_j').

With ``drive_law="engine"`` a drive is not a servo on a speed profile: from the operation's start
its generalized force is the motor characteristic minus friction (docs/model.md, 4.1),

    Q_j = Q_hold,j + s lambda(t) M_stall - (M_stall / omega_0) xi_j' - M_c tanh(xi_j' / v_eps),

s the sign of the travel, lambda rising linearly from 0 to 1 over the start-up time (the valve
opens), omega_0 the no-load speed (the lever's speed), M_c the Coulomb friction, v_eps = 1 % of
omega_0 (regularised). The operator releases where the coordinate passes the target; the brake
then stops the drive within the brake time and holds it (the servo law to a reference that starts
where the force is continuous), so the hold bound (model/hold.py) applies as after a profile.

The law is evaluated in native/src/drives.c (``Drive.engine``, filled by model/drives.py); this
module (light: no compiled code) holds its parameters, their validation and the time limit.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from model.crane import CraneParameters
from model.emergency import STOP_RAMP_DEFAULT_S, EmergencyStop
from model.errors import InputRangeError

DriveLaw = Literal["profile", "engine"]
DRIVE_LAWS = ("profile", "engine")

# operation type: (parameter prefix, unit of the force or torque, unit of the speed)
ENGINE_DRIVES: dict[str, tuple[str, str, str]] = {
    "slewing": ("slewing", "n_m", "rad_per_s"),
    "luffing": ("luffing", "n_m", "rad_per_s"),
    "hoisting": ("hoisting", "n", "m_per_s"),
    "telescoping": ("telescoping", "n", "m_per_s"),
    "driving": ("travel", "n", "m_per_s"),
}
FRICTION_SPEED_FRACTION = 0.01  # v_eps / omega_0: friction regularised over 1 % of the speed
# The release is due by start-up + LATE_FACTOR x travel / steady speed + LATE_MARGIN_S: for a
# rigid inertia the travel takes at most start-up + travel / speed + tau (tau = J omega_0 /
# M_stall, at most ~5 s for the slewing drive at the largest inertia of the chart); later is
# STATUS_ENGINE_LATE (never counted safe), not a shorter motion.
LATE_FACTOR = 1.25
LATE_MARGIN_S = 10.0
# The acceleration time the worst-moment emergency stop candidates assume (model/emergency.py
# works on trapezoids): the start-up plus twice a typical time constant (docs/model.md, 4.1).
NOMINAL_ACCELERATION_S = 2.0


@dataclass(frozen=True)
class Engine:
    """Motor characteristic and friction of one drive, and when the operator releases."""

    stall: float  # M_stall above the holding force, N m or N
    no_load_speed: float  # omega_0, rad/s or m/s
    friction: float  # Coulomb friction M_c, N m or N
    startup_s: float  # the characteristic builds up linearly over this time
    latest_s: float  # the release is due by this time after the operation's start
    brake_s: float  # the brake stops the drive within this time after the release
    late_fails: bool  # False: latest_s is an emergency stop (released there on purpose)

    @property
    def steady_speed(self) -> float:
        """Speed at which the characteristic balances the friction (no load), rad/s or m/s."""
        return self.no_load_speed * (1.0 - self.friction / self.stall)

    def motion_s(self) -> float:
        """Longest time the motion takes from its start to rest on the brake, s."""
        return self.latest_s + self.brake_s


def parameter_names(op_type: str) -> dict[str, str]:
    prefix, force, speed = ENGINE_DRIVES[op_type]
    return {
        "stall": f"{prefix}_engine_stall_{force}",
        "no_load_speed": f"{prefix}_engine_no_load_speed_{speed}",
        "friction": f"{prefix}_engine_friction_{force}",
        "startup": f"{prefix}_engine_startup_s",
    }


def engine_of(
    op_type: str,
    where: str,
    crane: CraneParameters,
    travel: float,
    no_load_speed: float,
    startup_s: float,
    stop: EmergencyStop | None,
) -> Engine:
    """The engine law of one operation; ``no_load_speed`` and ``startup_s`` validated already."""
    if op_type not in ENGINE_DRIVES:
        raise InputRangeError(
            f"{where}.drive_law",
            "engine",
            "'profile' for this operation ('engine': " + ", ".join(ENGINE_DRIVES) + ")",
            "the engine drive law is modelled for " + ", ".join(ENGINE_DRIVES),
        )
    names = parameter_names(op_type)
    stall, friction = crane[names["stall"]], crane[names["friction"]]
    if not friction < stall:
        raise InputRangeError(
            f"{where}.drive_law",
            "engine",
            f"a crane whose {names['friction']} is below {names['stall']}",
            "the drive's friction exceeds its stall torque: it cannot start",
        )
    engine = Engine(stall, no_load_speed, friction, startup_s, 0.0, STOP_RAMP_DEFAULT_S, True)
    due = startup_s + LATE_FACTOR * abs(travel) / engine.steady_speed + LATE_MARGIN_S
    if stop is not None and stop.at_s is not None:
        return Engine(
            stall,
            no_load_speed,
            friction,
            startup_s,
            min(stop.at_s, due),
            stop.ramp_s,
            stop.at_s >= due,
        )
    brake = STOP_RAMP_DEFAULT_S if stop is None else stop.ramp_s
    return Engine(stall, no_load_speed, friction, startup_s, due, brake, True)
