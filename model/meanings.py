"""What every field of the model's answers means (``model.types``, ``model.capacity_types``),
declared once, by the answer type's field name: the response schemas (app/api/schemas) take their
descriptions from here, and a test checks that every field of those types has one. Light.
"""

from __future__ import annotations

from model.inputs import BOWLES, PER_SUPPORT

# MaxLoadAnswer
MAX_LOAD: dict[str, str] = {
    "max_load_kg": (
        "Maximum permitted load, kg: the largest load SIMULATED and shown to keep every "
        "support down (never interpolated). 0 when limit is 'unstable'."
    ),
    "limit": (
        "What limits the load: 'lift-off' (an outrigger lifts off), 'ground-bearing' (a pad's"
        " peak pressure reaches the allowable), 'capacity' (rated capacity or winch), "
        "'structure' (the crane's strength at this radius and boom length), 'reach' (with more"
        " load the boom deflects so far that even at its highest elevation it does not reach "
        "the radius), "
        "'hoisting-factor' (a lift off the ground: static lift-off / EN 13001-2 phi_2), "
        "'validated-range' (above the answer the simulation leaves the model's validated "
        "range) or 'unstable' (a support lifts off even without load: do not lift)."
    ),
    "message": "Plain-words summary.",
    "bracket_kg": (
        "[safe, lifting]: the largest load simulated safe (= max_load_kg) and the smallest "
        "simulated to lift a support off, kg (null when capacity governs)."
    ),
    "iterations": "Bracket-narrowing iterations.",
    "simulations": "Simulations run.",
    "governing_support": "The support that governs.",
    "governing_support_name": "Position of the support on the carrier.",
    "min_support_force_n": (
        f"Minimum support force during the operation at max_load_kg, N, {PER_SUPPORT}."
    ),
    "min_support_force_time_s": "When each minimum occurred, s.",
    "min_support_force_slew_deg": "Slewing angle at each minimum, deg.",
    "hold_min_support_force_n": (
        "Lower bound of each support force over an unlimited hold after the motion, N, "
        f"{PER_SUPPORT} (empty when not computed)."
    ),
    "peak_support_force_n": f"Peak support force, N, {PER_SUPPORT}.",
    "static_support_force_n": f"Static support force at the start, N, {PER_SUPPORT}.",
    "reserve_n": f"Force kept in reserve, N, {PER_SUPPORT}.",
    "dynamic_factor_support": "Peak dynamic over peak static support force along the path.",
    "dynamic_factor_support_paper": (
        "The paper's definition: the largest support force over its initial static value, for"
        " the most amplified support."
    ),
    "dynamic_factor_boom": "Peak over static vertical boom-tip deflection.",
    "hoisting_factor_simulated": "Peak over static rope force (hoisting only).",
    "hoisting_factor_en13001_hc2": "EN 13001-2 phi_2 for hoisting class HC2 (hoisting only).",
    "static_limits": "Static limits beside the answer.",
    "pad_pressure_kpa": f"Peak pad (ground) pressure, kPa, {PER_SUPPORT}.",
    "ground_allowable_kpa": (
        "Allowable bearing pressure given or of the named ground class, kPa (null: derived "
        "from each support's compressibility, see allowable_pressure_kpa)."
    ),
    "warnings": "E.g. pad pressure above the allowable.",
    "upper_end_reason": "Why the bracket's upper end failed.",
    "elapsed_s": "Computation time, s (of the original computation).",
    "versions": "What the answer was computed with.",
    "probes": "Every simulated load, in order.",
    "hoisting_class": "The EN 13001-2 hoisting class used.",
    "hoisting_factor_en13001": (
        "EN 13001-2 phi_2 for that class (hoisting only): a lift off the ground is at most "
        "the static lift-off load / phi_2."
    ),
    "allowable_pressure_kpa": (
        f"Allowable bearing pressure used per support, kPa, {PER_SUPPORT}: given, of the "
        f"ground class, or {BOWLES}."
    ),
    "lift_off_only_max_load_kg": (
        "When ground bearing governs: the answer the outriggers alone would allow over every "
        "case of the uncertainty box, kg (null otherwise)."
    ),
    "mat_area_needed_m2": (
        f"Mat area per support, m2, {PER_SUPPORT}, when ground bearing governs: it keeps the "
        "peak pressure at the allowable at mat_area_load_kg at every case of the uncertainty "
        "box. Mats stiffen the ground: re-run with ground.mat_area_m2."
    ),
    "mat_area_load_kg": (
        "The load the mats of mat_area_needed_m2 bear, kg: the planned load, or the lift-off "
        "answer (lift_off_only_max_load_kg) when the plan is above it or none was given; mats "
        "cannot raise the lift-off limit (null when ground bearing does not govern)."
    ),
    "governing_case": "The envelope case that gives the answer (null: none).",
    "nominal_max_load_kg": (
        "The answer with the nominal parameter set at the governing ground, kg (null: no "
        "envelope was computed)."
    ),
    "cases": "Every envelope case with its own answer.",
}

# StaticLimits
STATIC_LIMITS: dict[str, str] = {
    "lift_off_kg": (
        "Static load at which the least loaded support reaches the reserve, kg; null: none at"
        " any load."
    ),
    "lift_off_slew_deg": "Slewing angle of that static lift-off, deg.",
    "lift_off_support": "Support that lifts off statically.",
    "tipping_kg": "Rigid-body tipping load about the support polygon, kg; null: none.",
    "tipping_slew_deg": "Slewing angle of the tipping load, deg.",
    "rated_asme_kg": (
        "ASME B30.5 rating: asme_fraction x tipping load, capped at capacity and strength, kg"
        " (for comparison)."
    ),
    "asme_fraction": "0.85 on outriggers, 0.75 on tyres.",
    "capacity_kg": "Rated capacity or winch pull x falls (hook block deducted), kg.",
    "structural_kg": (
        "The strength table's limit at this radius and boom length, at the start and end of "
        "the operation, kg (a published 22 t chart scaled to 16 t; docs/model.md)."
    ),
}

# EnvelopeCase
ENVELOPE_CASE: dict[str, str] = {
    "label": "Name of the case, e.g. 'nominal' or 'soft S1'.",
    "compressibility_mn_per_m3": f"Ground compressibility used, MN/m3, {PER_SUPPORT}.",
    "parameters": (
        "Crane parameters changed from the parameter set (name: value used); empty: the "
        "nominal set."
    ),
    "emergency_stop_s": (
        "When this case's emergency stop brakes, s after its operation starts (the stop was "
        "asked 'worst': each candidate moment is a case); re-run it with /v1/simulate and "
        "emergency_stop.at_s set to this. null: the motion without a stop."
    ),
}

# CaseAnswer
CASE: dict[str, str] = {
    "case": "The case.",
    "status": (
        "'searched' (max_load_kg is this case's own answer), 'kept down at the answer' "
        "(simulated at the answer: every support stayed down) or 'screened out' (its static "
        "lift-off load lies far above the governing case's)."
    ),
    "static_lift_off_kg": "Static lift-off load at this case, kg.",
    "max_load_kg": "The search's answer at this case, kg (when searched).",
    "limit": "What limits the load (when searched).",
    "simulations": "Simulations run for this case.",
}

# AngleLoad
ANGLE_LOAD: dict[str, str] = {
    "slew_deg": "Slew position, deg (0 rear, 90 right, 180 front).",
    "max_load_kg": (
        "kg. In static_hold: the static lift-off load (no motion, no dynamic allowance), a "
        "limit to compare with, not a permitted load. In motion_band: the permitted load for "
        "the planned motion, simulated at this start angle."
    ),
    "limit": "What limits it ('lift-off', 'capacity', 'unstable', ...).",
    "governing_support": "The support that governs (null: none).",
    "source": (
        "static_hold: 'sample' or 'trough (refined)'. motion_band: 'sample' (a max-load "
        "search there) or 'reading between samples, simulated at every case' (an estimate "
        "from the neighbouring samples, simulated at every case of the uncertainty box and "
        "kept within every limit)."
    ),
}

# MotionSample
MOTION_SAMPLE: dict[str, str] = {
    "slew_start_deg": "Where the motion starts, deg.",
    "source": (
        "Why sampled: 'grid', 'asked', 'static minimum', 'slew ends at the static minimum', or "
        "'a reading between samples that broke a limit when simulated'."
    ),
    "max_load_kg": "max-load's answer with the motion starting here, kg.",
    "limit": "What limits it (as in /v1/max-load).",
    "governing_support": "The support that governs.",
    "bracket_kg": "[safe, lifting] loads of that search, kg.",
    "nominal_max_load_kg": "With nominal parameters at the governing ground, kg.",
    "governing_case_label": "The envelope case that governs there.",
    "static_along_path_kg": "The static hold capacity along the motion's path, kg.",
    "simulations": "Simulations of that search.",
    "elapsed_s": "Time of that search, s.",
    "dynamic_ends": (
        "The governing case's values with no static effect (damping, the slewing drive's "
        "stiffness: the ends its search found worse); the readings beside it are checked "
        "with them."
    ),
    "mass_twin": (
        "Where a mass's or centre of gravity's end was confirmed worse by simulation and that "
        "case governs: the case; the readings beside it are checked with it too."
    ),
}

# CapacityAround
CAPACITY_AROUND: dict[str, str] = {
    "static_hold": (
        "The static lift-off load (no motion; a limit, not a permitted load) every "
        "static_step_deg plus its troughs. Between two samples read the LOWER neighbour "
        "(every trough is a sample, so the curve is monotone between samples)."
    ),
    "static_minimum": "The static lift-off load's minimum over 360 deg.",
    "motion": "The planned motion: one max-load search per sampled start angle.",
    "motion_band": (
        "The permitted load for the planned motion at every static_hold angle, each one "
        "simulated: a sample, or a reading between samples (the lower of the lower neighbour "
        "and the static capacity along the path times the neighbours' lower dynamic ratio) "
        "simulated at every case of the uncertainty box and kept within every limit. A "
        "reading that broke a limit is replaced by a search there; one that could not be "
        "simulated in time is left out (warnings). Between two entries nothing was simulated."
    ),
    "angle_is_slew_start": (
        "True (a slewing operation): the motion curve's angle is where it starts."
    ),
    "slew_travel_deg": "Slewing travel of the operation, deg (signed).",
    "static_step_deg": "Step of the static samples, deg.",
    "motion_step_deg": "Step of the motion samples used, deg.",
    "capacity_kg": "Structural capacity, kg.",
    "simulations": "Simulations run in all (searches and the readings' checks).",
    "elapsed_s": "Computation time, s.",
    "versions": "What the answer was computed with.",
    "warnings": "E.g. the motion step was coarsened, or readings were left out.",
}
