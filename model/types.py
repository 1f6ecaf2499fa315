"""The model's value types: what a query asks and what an answer says.

Importable without the compiled model (no ``model.native``), so the web process can build and
check requests and shape answers without loading the simulator. Units are in the names.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

from model.configuration import Configuration
from model.operations import Operation, Static

Quad = tuple[float, float, float, float]
# What limits the answer (docs/model.md, 8): a support lifts off; a pad's peak pressure reaches
# the allowable; the crane's rated capacity or winch; the boom's reach (it deflects with the
# load); EN 13001-2 phi_2 for a lift off the ground; above the answer the simulation leaves the
# validated range; unstable without load.
Limit = Literal[
    "lift-off",
    "ground-bearing",
    "structure",
    "capacity",
    "reach",
    "hoisting-factor",
    "validated-range",
    "unstable",
]
HoistingClass = Literal["HC1", "HC2", "HC3", "HC4"]  # EN 13001-2 (phi_2: static_limits)


@dataclass(frozen=True)
class Scenario:
    """A configuration, a boom position and the operations performed together."""

    config: Configuration = field(default_factory=Configuration)
    boom_length_m: float = 14.0
    radius_m: float | None = None  # loaded radius; or give elevation_deg
    elevation_deg: float | None = 45.0
    rope_length_m: float | None = None
    slew_start_deg: float = 0.0
    operations: tuple[Operation, ...] = (Static(),)
    variant: str = "full"
    initial_sway_deg: tuple[float, float] = (0.0, 0.0)  # (in the luffing plane, across)
    # Extra initial displacements (coordinate index, m or rad) of elastic coordinates: checks.
    initial_offset: tuple[tuple[int, float], ...] = ()


@dataclass(frozen=True)
class Reserve:
    """Minimum support force kept: max(force_n, fraction x static force of that support)."""

    force_n: float = 0.0
    fraction_of_static: float = 0.0


@dataclass(frozen=True)
class GroundRange:
    """Compressibility c_p of one support as a closed range, MN/m^3 (min == max: a point)."""

    min_mn_per_m3: float
    max_mn_per_m3: float


@dataclass(frozen=True)
class LiftQuery:
    """One max-load question. ``ground_ranges`` (per support S0..S3), when given, replaces the
    configuration's point compressibility: the answer is then the minimum over that box."""

    config: Configuration = field(default_factory=Configuration)
    radius_m: float = 9.0
    boom_length_m: float = 14.0
    operations: tuple[Operation, ...] = (Static(),)
    variant: str = "full"
    reserve: Reserve = field(default_factory=Reserve)
    slew_start_deg: float = 0.0
    rope_length_m: float | None = None
    tolerance_kg: float | None = None
    ground_allowable_kpa: float | None = None
    ground_ranges: tuple[GroundRange, GroundRange, GroundRange, GroundRange] | None = None
    envelope: bool = True  # minimum over the documented parameter bands (docs/model.md, 8.2)
    # The peak dynamic pad pressure must stay at or below the allowable (ground_allowable_kpa,
    # or derived from each support's c_p: model.ground); False: lift-off alone (comparisons).
    bearing_limit: bool = True
    # The load the planner means to lift, kg: mat advice aims at it (None: the lift-off limit).
    planned_load_kg: float | None = None
    # EN 13001-2 hoisting class for phi_2 of a lift off the ground (HC1 to HC4)
    hoisting_class: HoistingClass = "HC2"
    # The parameter bands (name, low, high) the boom's reach is taken over (model/reach.py):
    # the envelope's cases carry their query's (model.envelope.case_query), whose crane has
    # lost the bands of the values the case sets; empty: an envelope query's own bands.
    reach_bands: tuple[tuple[str, float, float], ...] = ()


def lowest_static_kg(lift_off_kg: float, capacity_kg: float, structural_kg: float) -> float:
    """The lowest static limit, kg: what the envelope ranks its cases by (docs/model.md 8.2).
    Tipping is not among them: the ASME rated load derived from it is reported, not ranked."""
    return min(lift_off_kg, capacity_kg, structural_kg)


@dataclass(frozen=True)
class StaticLimits:
    lift_off_kg: float
    lift_off_slew_deg: float
    lift_off_support: int
    tipping_kg: float
    tipping_slew_deg: float
    rated_asme_kg: float
    asme_fraction: float
    capacity_kg: float  # rated capacity, winch line pull x falls - hook block
    # the strength table (model/structure.py) at the start and end of the operation, kg
    structural_kg: float = math.inf

    @property
    def lowest_kg(self) -> float:
        return lowest_static_kg(self.lift_off_kg, self.capacity_kg, self.structural_kg)


@dataclass(frozen=True)
class EnvelopeCase:
    """One point of the uncertainty box: ground per support and parameter overrides.

    ``parameters`` maps crane parameter names (as in the parameter set) to the values used;
    an empty mapping is the nominal parameter set. Re-run it with /v1/simulate.
    """

    label: str
    compressibility_mn_per_m3: Quad
    parameters: dict[str, float] = field(default_factory=dict)
    # an operation's emergency stop asked "at the worst moment": this case brakes at this time
    # (s from the operation's start); None: the motion without a stop
    emergency_stop_s: float | None = None


@dataclass(frozen=True)
class CaseAnswer:
    """What was done at one envelope case.

    status: "searched" (max_load_kg is that case's own answer), "kept down at the answer" (the
    answer was simulated at this case and kept every support down), or "not needed: the answer
    is already zero" (another case is unstable). docs/model.md, 8.2.
    """

    case: EnvelopeCase
    status: str
    static_lift_off_kg: float
    max_load_kg: float | None = None
    limit: str | None = None
    simulations: int = 0


@dataclass(frozen=True)
class MaxLoadAnswer:
    max_load_kg: float
    limit: str  # "lift-off", "capacity", "unstable"
    message: str
    bracket_kg: tuple[float, float | None]
    iterations: int
    simulations: int
    governing_support: int | None
    governing_support_name: str | None
    min_support_force_n: list[float]  # at the answer, per support, over the simulated window
    min_support_force_time_s: list[float]
    min_support_force_slew_deg: list[float]
    # Lower bound of each support force over an unlimited hold after the motion (N).
    hold_min_support_force_n: list[float]
    peak_support_force_n: list[float]
    static_support_force_n: list[float]
    reserve_n: list[float]
    dynamic_factor_support: float | None
    # the paper's definition: the largest over the initial static value, of the most amplified
    # support
    dynamic_factor_support_paper: float | None
    dynamic_factor_boom: float | None
    hoisting_factor_simulated: float | None
    hoisting_factor_en13001_hc2: float | None
    static_limits: StaticLimits
    pad_pressure_kpa: list[float]
    ground_allowable_kpa: float | None
    warnings: list[str]
    upper_end_reason: str | None
    elapsed_s: float
    versions: dict[str, str]
    probes: list[tuple[float, bool, str]]
    # phi_2 of EN 13001-2 for the query's hoisting class (None without hoisting)
    hoisting_class: str = "HC2"
    hoisting_factor_en13001: float | None = None
    # Ground bearing: allowable pressure per support (kPa) and, when it governs, the lift-off
    # answer without it and the mat area per support (m^2) that admits that load.
    allowable_pressure_kpa: list[float] = field(default_factory=list)
    lift_off_only_max_load_kg: float | None = None
    mat_area_needed_m2: list[float] = field(default_factory=list)
    # the load those mats bear, kg: the planned load, or the lift-off answer when the plan is
    # above it (or none was given)
    mat_area_load_kg: float | None = None
    # The envelope: the answer above is the minimum over these cases (one case when off).
    governing_case: EnvelopeCase | None = None
    nominal_max_load_kg: float | None = None  # nominal parameters at the governing ground
    cases: list[CaseAnswer] = field(default_factory=list)
