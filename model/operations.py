"""Operations an operator knows (angles, distances, speeds, ramps) and their drive profiles.

With drive_law "profile" (the default) a drive follows a trapezoidal speed profile: linear
acceleration over ramp_s to speed, constant speed, linear deceleration over ramp_s, covering the
travel. Speeds and ramps default to the crane's data (the paper's slewing speed 0.0675 1/s).
With drive_law "engine" (every drive) the drive runs on its motor
characteristic minus friction until the operator releases at the target (model/engine.py): the
speed is then the no-load speed the lever sets and ramp_s the start-up time. An engine drive
with no travel is never started: it holds, as a profile of zero travel does.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from model.crane import CraneParameters
from model.emergency import STOP_RAMP_RANGE_S, EmergencyStop, stopped
from model.engine import (
    ENGINE_DRIVES,
    NOMINAL_ACCELERATION_S,
    DriveLaw,
    Engine,
    engine_of,
    parameter_names,
)
from model.errors import InputRangeError
from model.layout import LENGTH, LUFF, ROPE, SLEW, TRAVEL

# Bounds the model was built for, declared once: the request schemas take them from here.
RAMP_RANGE_S = (0.1, 30.0)  # acceleration / deceleration ramps
START_RANGE_S = (0.0, 120.0)  # when a drive starts after t = 0


@dataclass(frozen=True)
class Profile:
    """Reference motion of one drive coordinate: travel (m or rad) at speed with ramps."""

    coordinate: int
    travel: float
    speed: float
    ramp_s: float
    start_s: float
    stop_ramp_s: float | None = None  # deceleration ramp when it differs (emergency stop)
    # drive_law "engine": the characteristic; travel is then the target, speed the steady speed
    # and ramp_s an acceleration time for the emergency-stop candidates (model/engine.py)
    engine: Engine | None = None

    @property
    def duration_s(self) -> float:
        if self.engine is not None:
            return self.engine.motion_s()
        if self.travel == 0.0:
            return 0.0
        # v / a = ramp_s: written without the acceleration, which underflows for tiny speeds
        dist, v, ramp = abs(self.travel), self.speed, self.ramp_s
        down = self.ramp_s if self.stop_ramp_s is None else self.stop_ramp_s
        if 0.5 * v * (ramp + down) > dist:  # triangular: the speed is never reached
            return math.sqrt(2 * dist * (ramp + down) / v)
        return dist / v + 0.5 * (ramp + down)


@dataclass(frozen=True)
class Static:
    """No motion: the crane holds the load (the static case)."""

    type: Literal["static"] = "static"


@dataclass(frozen=True)
class Slewing:
    """Slew the platform by angle_deg (+: from over the rear towards the right)."""

    angle_deg: float = 120.0
    speed_rad_per_s: float | None = None
    ramp_s: float | None = None
    start_s: float = 0.0
    emergency_stop: EmergencyStop | None = None  # the brake stops the slew (model/emergency.py)
    drive_law: DriveLaw = "profile"  # "engine": motor characteristic minus friction
    type: Literal["slewing"] = "slewing"


@dataclass(frozen=True)
class Luffing:
    """Change the boom elevation by angle_deg (+: raise the boom, the radius shrinks)."""

    angle_deg: float = -10.0
    speed_rad_per_s: float | None = None
    ramp_s: float | None = None
    start_s: float = 0.0
    emergency_stop: EmergencyStop | None = None
    drive_law: DriveLaw = "profile"  # "engine": motor characteristic minus friction
    type: Literal["luffing"] = "luffing"


@dataclass(frozen=True)
class Hoisting:
    """Hoist (+) or lower (-) the hook by distance_m.

    load_on_ground: the load rests on the ground with a slack rope (slack_m of rope to take in)
    and is lifted off; otherwise the load hangs on a tight rope from the start.
    """

    distance_m: float = 1.0
    speed_m_per_s: float | None = None
    ramp_s: float | None = None
    start_s: float = 0.0
    load_on_ground: bool = False
    slack_m: float = 0.05
    drive_law: DriveLaw = "profile"  # "engine": motor characteristic minus friction
    type: Literal["hoisting"] = "hoisting"


@dataclass(frozen=True)
class Telescoping:
    """Extend (+) or retract (-) the boom by distance_m."""

    distance_m: float = 1.0
    speed_m_per_s: float | None = None
    ramp_s: float | None = None
    start_s: float = 0.0
    drive_law: DriveLaw = "profile"  # "engine": motor characteristic minus friction
    type: Literal["telescoping"] = "telescoping"


@dataclass(frozen=True)
class Driving:
    """Drive the carrier forwards (+) by distance_m on its tyres (pick and carry)."""

    distance_m: float = 5.0
    speed_m_per_s: float | None = None
    ramp_s: float | None = None
    start_s: float = 0.0
    drive_law: DriveLaw = "profile"  # "engine": tractive characteristic minus rolling resistance
    type: Literal["driving"] = "driving"


Operation = Static | Slewing | Luffing | Hoisting | Telescoping | Driving

MAX_MOTION_S = 300.0
"""Longest motion (one drive, ramps included) simulated: a lower speed is refused."""


def _min_speed(travel: float, ramp_s: float) -> float:
    """The lowest speed whose motion over ``travel`` ends within MAX_MOTION_S, rounded up to
    three significant digits (so that the bound a refusal states is itself accepted)."""
    if abs(travel) < 1e-9:  # no motion (a subnormal travel made log10 below fail: a 500)
        return 0.0
    exact = abs(travel) / (MAX_MOTION_S - ramp_s)  # trapezoid: duration = travel / v + ramp
    scale = 10.0 ** (2 - math.floor(math.log10(exact)))
    return math.ceil(exact * scale) / scale


def _speed(
    field: str, given: float | None, default: float, maximum: float, minimum: float
) -> float:
    v = default if given is None else given
    if not 0 < v <= maximum:
        raise InputRangeError(
            field, v, f"0 < speed <= {maximum}", "speed outside the drive's range"
        )
    if v < minimum:
        raise InputRangeError(
            field,
            v,
            f"{minimum:g} to {maximum:g}",
            f"speed too low: this motion would take longer than {MAX_MOTION_S:g} s",
        )
    return v


def _ramp(field: str, given: float | None, default: float) -> float:
    r = default if given is None else given
    lo, hi = RAMP_RANGE_S
    if not lo <= r <= hi:
        raise InputRangeError(
            field, r, f"{lo:g} to {hi:g} s", "ramp time outside the modelled range"
        )
    return r


# operation type: (drive coordinate, crane parameter prefix of its speeds and ramp, speed unit)
_DRIVES: dict[str, tuple[int, str, str]] = {
    "slewing": (SLEW, "slewing", "rad_per_s"),
    "luffing": (LUFF, "luffing", "rad_per_s"),
    "hoisting": (ROPE, "hoisting", "m_per_s"),
    "telescoping": (LENGTH, "telescoping", "m_per_s"),
    "driving": (TRAVEL, "travel", "m_per_s"),
}


def _travel(op: Operation) -> float:
    """Signed travel of the drive coordinate, rad or m."""
    if isinstance(op, Slewing | Luffing):
        return math.radians(op.angle_deg)
    if isinstance(op, Hoisting):
        # the drum takes in rope: xi_13 (tip to load) shortens by the hoisted distance
        return -op.distance_m
    assert isinstance(op, Telescoping | Driving)
    return op.distance_m


def profiles(operations: tuple[Operation, ...], crane: CraneParameters) -> list[Profile]:
    """Drive profiles of operations performed together; one operation per drive."""
    out: list[Profile] = []
    seen: set[int] = set()
    for k, op in enumerate(operations):
        if isinstance(op, Static):
            continue
        # field paths as in a request: "operation.x" for one operation, "operation[k].x" for more
        where = f"operation[{k}]" if len(operations) > 1 else "operation"
        coordinate, drive, unit = _DRIVES[op.type]
        speed_field = f"speed_{unit}"
        travel = _travel(op)
        # an engine with nothing to travel is never started: the drive holds, as a zero profile
        if getattr(op, "drive_law", "profile") == "engine" and (
            travel != 0.0 or op.type not in ENGINE_DRIVES
        ):
            prof = _engine_profile(op, where, crane, travel)
        else:
            ramp = _ramp(f"{where}.ramp_s", op.ramp_s, crane[f"{drive}_ramp_default_s"])
            prof = Profile(
                coordinate,
                travel,
                _speed(
                    f"{where}.{speed_field}",
                    getattr(op, speed_field),
                    crane[f"{drive}_speed_default_{unit}"],
                    crane[f"{drive}_speed_max_{unit}"],
                    _min_speed(travel, ramp),
                ),
                ramp,
                op.start_s,
            )
        stop = getattr(op, "emergency_stop", None)
        if stop is not None and stop.at_s is not None:
            lo, hi = STOP_RAMP_RANGE_S
            if not lo <= stop.ramp_s <= hi:
                field = f"{where}.emergency_stop.ramp_s"
                raise InputRangeError(field, stop.ramp_s, f"{lo:g} to {hi:g} s", "brake time")
            if prof.engine is None:  # an engine drive is released at the stop instead
                prof = stopped(prof, stop)
        if prof.coordinate in seen:
            raise InputRangeError(
                "operation", op.type, "one operation per drive", "the same drive appears twice"
            )
        if not START_RANGE_S[0] <= op.start_s <= START_RANGE_S[1]:
            raise InputRangeError(
                f"{where}.start_s",
                op.start_s,
                f"{START_RANGE_S[0]:g} to {START_RANGE_S[1]:g} s",
                "start time out of range",
            )
        seen.add(prof.coordinate)
        out.append(prof)
    return out


def _engine_profile(op: Operation, where: str, crane: CraneParameters, travel: float) -> Profile:
    """drive_law "engine": the speed field sets the no-load speed, ramp_s the start-up time."""
    if op.type not in ENGINE_DRIVES:
        engine_of(op.type, where, crane, travel, 0.0, 0.0, None)  # refuses the operation
    if isinstance(op, Hoisting) and op.load_on_ground:
        raise InputRangeError(
            f"{where}.drive_law",
            "engine",
            "'profile' for a load lifted off the ground",
            "the engine law's winch pulls on a tight rope only",
        )
    coordinate, drive, unit = _DRIVES[op.type]
    names = parameter_names(op.type)
    given = getattr(op, "ramp_s", None)
    startup = crane[names["startup"]] if given is None else _ramp(f"{where}.ramp_s", given, 0.0)
    no_load = _speed(
        f"{where}.speed_{unit}",
        getattr(op, f"speed_{unit}"),
        crane[names["no_load_speed"]],
        crane[f"{drive}_speed_max_{unit}"],
        _min_speed(travel, startup),
    )
    stop = getattr(op, "emergency_stop", None)
    engine = engine_of(op.type, where, crane, travel, no_load, startup, stop)
    accel = startup + NOMINAL_ACCELERATION_S
    start = getattr(op, "start_s", 0.0)
    return Profile(coordinate, travel, engine.steady_speed, accel, start, engine=engine)


def load_on_ground(operations: tuple[Operation, ...]) -> Hoisting | None:
    for op in operations:
        if isinstance(op, Hoisting) and op.load_on_ground:
            return op
    return None
