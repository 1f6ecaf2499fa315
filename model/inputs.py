"""What a request may say: every input's meaning and bound, declared once (light: no compiled
model). The request schemas (app/api/schemas) are built from these and the model's own types
(an operation's fields and defaults are its dataclass's), so the OpenAPI document quotes the
model. A text's ``{}`` is the bound as ``model.bounds.Bound`` writes it (``m, 2.5 to 30``).
"""

from __future__ import annotations

from dataclasses import dataclass

from model import bounds as b
from model.bounds import LOAD_CLEARANCE_M, Bound
from model.crane import DEFAULT_CRANE_ID, get_crane
from model.ground import BOWLES_KS_PER_QA


@dataclass(frozen=True)
class In:
    """One input: its meaning (``{}``: where the bound is quoted) and its bound, if a number."""

    text: str
    bound: Bound | None = None

    def __str__(self) -> str:
        return self.text.format(self.bound) if self.bound is not None else self.text


@dataclass(frozen=True)
class Count:
    """How many items a list input takes."""

    lo: int
    hi: int

    def __str__(self) -> str:
        return f"{self.lo} to {self.hi}"


RADII, BOOM_LENGTHS, OPERATIONS = Count(1, 12), Count(1, 8), Count(1, 6)
PER_SUPPORT = "per support [S0 front-left, S1 rear-left, S2 rear-right, S3 front-right]"
BOWLES = f"1000 c_p / {BOWLES_KS_PER_QA:g} (Bowles, safety factor 3)"
_C = "{} (the range the model was validated for)"
_PAD_M = get_crane(DEFAULT_CRANE_ID)["outrigger_pad_diameter_m"]
_CRANE_OWN = "(GET /v1/cranes/{{id}}); null: the crane's default."

# The lift
RADIUS = In("Loaded radius (slewing axis to hook), {}; must be reachable.", b.RADIUS_M)
BOOM_LENGTH = In(
    "Telescopic boom length, {} over the shipped cranes, within the crane's own range "
    "(GET /v1/cranes/{{id}}).",
    b.BOOM_LENGTH_M,
)
SLEW_START = In("Slewing angle at the start, {} (0: boom over the rear).", b.SLEW_ANGLE_DEG)
ROPE_LENGTH = In(
    "Rope length, boom tip to load centre, {}; null: the load centre "
    f"{LOAD_CLEARANCE_M:g} m above the ground.",
    b.ROPE_LENGTH_M,
)
LOAD = In(
    "Payload (the model adds the hook block), kg, 0 to the crane's rated capacity "
    f"({b.LOAD_KG.hi:g} kg over the shipped cranes).",
    b.LOAD_KG,
)
PLANNED_LOAD = In(
    "The load you mean to lift, kg: when ground bearing governs, the advised mat area "
    "(mat_area_needed_m2) is for this load. null: for the lift-off limit.",
    b.LOAD_KG,
)
SLOPE_ALONG = In("Ground slope along the carrier (paper alpha_1), {}.", b.SLOPE)
SLOPE_ACROSS = In("Ground slope across the carrier (paper alpha_2), {}.", b.SLOPE)
RESERVE_FORCE = In("Minimum force kept on every support, {}.", b.RESERVE_FORCE_N)
RESERVE_FRACTION = In(
    "Minimum force kept, as a fraction of each support's static force, {}.", b.RESERVE_FRACTION
)

# The ground
COMPRESSIBILITY = In(
    "Ground compressibility (modulus of subgrade reaction) c_p, " + _C + ": one number for all "
    "four supports, a range `{{min, max}}` for all four, or a list of four items (each a number or "
    "a range) in support order [S0 front-left, S1 rear-left, S2 rear-right, S3 front-right]. "
    "A range makes the answer the minimum over it. Overrides the class's value.",
    b.COMPRESSIBILITY,
)
RANGE_MIN = In(f"Lowest compressibility, {_C}.", b.COMPRESSIBILITY)
RANGE_MAX = In(f"Highest compressibility, {_C}.", b.COMPRESSIBILITY)
ALLOWABLE = In(
    "Allowable bearing pressure of the ground, {} (a geotechnical figure for the site). "
    "Overrides the class's; without either it is derived from each support's compressibility "
    f"as {BOWLES}.",
    b.ALLOWABLE_KPA,
)
MAT_AREA = In(
    "Area of the mat (load spreader) under each support, {}: one number for all four or a list "
    "[S0..S3]. It replaces the pad area in the ground stiffness (c_t = c_p x area) and the "
    f"bearing pressure. null: the bare outrigger pads ({_PAD_M:g} m across on "
    f"{DEFAULT_CRANE_ID}) or tyres.",
    b.MAT_AREA,
)

# A simulation
DURATION = In(
    "Simulated time, {}; null: the motion plus a run-out of one load-sway period (at least "
    "5 s), the run-out the max-load search simulates before its hold bound.",
    b.DURATION_S,
)
SWAY = In("Initial load sway [in the luffing plane, across it], {} each.", b.SWAY_DEG)
SAMPLE_INTERVAL = In(
    f"Output sample interval, {{}}; at most {b.MAX_SAMPLES} samples (duration / interval + 1) "
    "per answer.",
    b.SAMPLE_INTERVAL_S,
)

# Operations: the fields of model.operations' dataclasses, by name (and by type where they differ)
RAMP = In("Acceleration (= deceleration) ramp time, {}; null: the crane's default.", b.RAMP_S)
START = In("Time the drive starts, s after t = 0, {0.numbers}.", b.START_S)
DRIVE_LAW = In(
    "'profile' (default): the drive follows a ramped speed profile. 'engine': the paper's drive "
    "law, its motor characteristic minus friction (docs/model.md 4.1): the speed is then the "
    "no-load speed the lever sets, ramp_s the start-up time, and the operator releases at the "
    "target onto the brake."
)
STOP_AT = In(
    "When the brake is applied, s after the operation starts, {0.numbers}; 'worst': at the worst "
    "moment (the answer is then the minimum over the candidate moments and the motion without "
    "a stop).",
    b.STOP_AT_S,
)
STOP_RAMP = In("Time the brake takes to stop the drive from full speed, {}.", b.STOP_RAMP_S)


def _speed(what: str, parameter: str, bound: Bound, more: str = "") -> In:
    text = f"{what} speed, {bound.unit}, > 0 and at most the crane's {parameter} "
    return In(text + _CRANE_OWN + more, bound)


OPERATION_FIELDS: dict[str, dict[str, In]] = {
    "slewing": {
        "angle_deg": In("Slewing angle, {}.", b.SLEW_ANGLE_DEG),
        "speed_rad_per_s": _speed(
            "Slewing", "slewing_speed_max_rad_per_s", b.SLEW_SPEED, " The paper's speed is 0.0675."
        ),
    },
    "luffing": {
        "angle_deg": In("Elevation change, {} (+: raise).", b.LUFF_ANGLE_DEG),
        "speed_rad_per_s": _speed("Luffing", "luffing_speed_max_rad_per_s", b.LUFF_SPEED),
    },
    "hoisting": {
        "distance_m": In("Hook travel, {} (+: up).", b.HOIST_DISTANCE_M),
        "speed_m_per_s": _speed("Hoisting", "hoisting_speed_max_m_per_s", b.HOIST_SPEED),
        "load_on_ground": In(
            "true: the load starts on the ground with a slack rope and is lifted off; false: "
            "it hangs on a tight rope from the start."
        ),
        "slack_m": In("Slack rope taken in before the load lifts, {}.", b.SLACK_M),
    },
    "telescoping": {
        "distance_m": In("Boom length change, {} (+: extend).", b.TELESCOPE_DISTANCE_M),
        "speed_m_per_s": _speed("Telescoping", "telescoping_speed_max_m_per_s", b.TELESCOPE_SPEED),
    },
    "driving": {
        "distance_m": In("Travel distance, {} (+: forwards).", b.DRIVE_DISTANCE_M),
        "speed_m_per_s": _speed("Travel", "travel_speed_max_m_per_s", b.TRAVEL_SPEED),
    },
}
DRIVE_FIELDS = {
    "ramp_s": RAMP,
    "start_s": START,
    "drive_law": DRIVE_LAW,
    "emergency_stop": In("An emergency stop of this drive (null: none)."),
    "type": In("Operation type."),
}
OPERATION_NOTES = {"driving": " Needs support 'tyres'."}
