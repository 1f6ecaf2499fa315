"""A crane configuration (crane, supports, ground, slope, load) and its runtime parameter vector."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np

from model.boom import mass_taper
from model.crane import CraneParameters, get_crane
from model.layout import PARAMETER_INDEX, PARAMETER_NAMES

GRAVITY_M_PER_S2 = 9.80665
_B_T = [PARAMETER_INDEX[f"b_t{i}"] for i in range(4)]
_M_LOAD = PARAMETER_INDEX["m_load"]
_KEPT_VECTORS = 512  # configurations whose load-independent p is kept, per crane parameter set
SupportKind = Literal["outriggers", "tyres"]


@dataclass(frozen=True)
class Configuration:
    """Everything but the operation. Compressibility c_p per support S0..S3 in MN/m^3."""

    crane: CraneParameters = field(default_factory=get_crane)
    support: SupportKind = "outriggers"
    compressibility_mn_per_m3: tuple[float, float, float, float] = (50.0, 50.0, 50.0, 50.0)
    slope_longitudinal_deg: float = 0.0  # paper alpha_1, about y
    slope_transverse_deg: float = 0.0  # paper alpha_2, about x
    load_kg: float = 0.0  # payload; the hook block is added
    # Mat (load spreader) area under each support S0..S3, m^2: replaces the pad or tyre contact
    # area in the ground stiffness c_t = c_p A and in the bearing pressure. None: no mats.
    mat_area_m2: tuple[float, float, float, float] | None = None
    damping: bool = True  # False: every damper of (29) and of the drives off (tests)

    def with_(self, **changes: object) -> Configuration:
        return replace(self, **changes)  # type: ignore[arg-type]

    @property
    def suspended_mass_kg(self) -> float:
        return self.load_kg + self.crane["hook_block_mass_kg"]

    def rotation_02(self) -> np.ndarray:
        """A02 = A01 A12 of eqs (6)-(7): frame-2 vectors to frame 0."""
        a1 = math.radians(self.slope_longitudinal_deg)
        a2 = math.radians(self.slope_transverse_deg)
        a01 = np.array(
            [[math.cos(a1), 0, math.sin(a1)], [0, 1, 0], [-math.sin(a1), 0, math.cos(a1)]]
        )
        a12 = np.array(
            [[1, 0, 0], [0, math.cos(a2), math.sin(a2)], [0, -math.sin(a2), math.cos(a2)]]
        )
        return np.asarray(a01 @ a12)

    def support_geometry(self) -> dict[str, float]:
        c = self.crane
        if self.support == "outriggers":
            return {
                "L1": c["outrigger_front_track_m"],
                "L2": c["outrigger_rear_track_m"],
                "L4": c["outrigger_front_distance_m"],
                "L5": c["outrigger_rear_distance_m"],
            }
        return {
            "L1": c["tyre_front_track_m"],
            "L2": c["tyre_rear_track_m"],
            "L4": c["tyre_front_distance_m"],
            "L5": c["tyre_rear_distance_m"],
        }

    def pad_areas_m2(self) -> list[float]:
        """Area bearing on the ground under each support, m^2 (mats if given)."""
        if self.mat_area_m2 is not None:
            return list(self.mat_area_m2)
        c = self.crane
        if self.support == "outriggers":
            return [math.pi * c["outrigger_pad_diameter_m"] ** 2 / 4] * 4
        front, rear = c["tyre_front_contact_area_m2"], c["tyre_rear_contact_area_m2"]
        return [front, rear, rear, front]

    def ground_stiffness_n_per_m(self) -> list[float]:
        """c_t,i = c_p,i x pad area (PRODUCT.md; Bowles' modulus of subgrade reaction)."""
        return [
            cp * 1e6 * area
            for cp, area in zip(self.compressibility_mn_per_m3, self.pad_areas_m2(), strict=True)
        ]

    def support_stiffness_n_per_m(self) -> list[float]:
        c = self.crane
        if self.support == "outriggers":
            return [c["outrigger_stiffness_n_per_m"]] * 4
        front, rear = c["tyre_front_stiffness_n_per_m"], c["tyre_rear_stiffness_n_per_m"]
        return [front, rear, rear, front]

    def total_mass_kg(self, with_load: bool = True) -> float:
        c = self.crane
        m = (
            c["carrier_mass_kg"]
            + 4 * c["outrigger_mass_kg"]
            + c["superstructure_mass_kg"]
            + c["counterweight_mass_kg"]
            + c["boom_mass_kg"]
            + c["boom_head_mass_kg"]
        )
        return m + (self.suspended_mass_kg if with_load else 0.0)

    def parameter_vector(
        self, suspended: bool = True, boom_length_m: float | None = None
    ) -> np.ndarray:
        """The generated code's p. suspended=False: the load rests on the ground (no mass).

        boom_length_m: sets the boom's mass distribution from its sections' extension
        (model/boom.py); None: that of the retracted boom (checks of the generated code).
        The values that do not depend on the load are kept per crane parameter set and
        configuration (the searches ask for thousands of loads); the rest is computed here."""
        key = (
            self.support,
            self.compressibility_mn_per_m3,
            self.slope_longitudinal_deg,
            self.slope_transverse_deg,
            self.mat_area_m2,
            self.damping,
            boom_length_m,
        )
        kept: dict[object, np.ndarray] = self.crane.__dict__.setdefault("_vectors", {})
        base = kept.get(key)
        if base is None:
            if len(kept) >= _KEPT_VECTORS:
                kept.clear()
            base = kept[key] = self._vector(boom_length_m)
        p = base.copy()
        ct = self.ground_stiffness_n_per_m()
        ch = self.support_stiffness_n_per_m()
        zeta_g = self.crane["ground_damping_ratio"] if self.damping else 0.0
        share = self.total_mass_kg() / 4
        for i in range(4):
            k = 1 + ct[i] / ch[i]
            c_eff = ct[i] * ch[i] / (ct[i] + ch[i])
            # damper on xi_i: 2 zeta k^2 sqrt(c_eff m), m = a quarter of the crane.
            p[_B_T[i]] = 2 * zeta_g * k * k * math.sqrt(c_eff * share)
        p[_M_LOAD] = self.suspended_mass_kg if suspended else 0.0
        return p

    def _vector(self, boom_length_m: float | None) -> np.ndarray:
        """p without its load-dependent values (the ground dampers, m_load)."""
        c = self.crane
        g2 = self.rotation_02().T @ np.array([0.0, 0.0, -GRAVITY_M_PER_S2])
        ct = self.ground_stiffness_n_per_m()
        ch = self.support_stiffness_n_per_m()
        values: dict[str, float] = {"g_x2": g2[0], "g_y2": g2[1], "g_z2": g2[2]}
        for i in range(4):
            values[f"c_t{i}"] = ct[i]
            values[f"c_h{i}"] = ch[i]
            values[f"b_t{i}"] = math.nan  # load-dependent: parameter_vector
        values.update(self.support_geometry())
        beta_ch = c["chassis_damping_s"] if self.damping else 0.0
        values.update(
            h=c["support_height_m"],
            L7=c["slewing_ring_height_m"],
            L8=c["boom_foot_behind_axis_m"],
            L9=c["boom_foot_height_m"],
            L12=c["counterweight_height_above_foot_m"],
            L13=c["counterweight_behind_foot_m"],
            m_c=c["carrier_mass_kg"],
            x_c=c["carrier_cg_x_m"],
            z_c=c["carrier_cg_z_m"],
            I_cx=c["carrier_inertia_roll_kg_m2"],
            I_cy=c["carrier_inertia_pitch_kg_m2"],
            I_cz=c["carrier_inertia_yaw_kg_m2"],
            m_o=c["outrigger_mass_kg"],
            m_b4=c["front_beam_modal_mass_kg"],
            m_b5=c["rear_beam_modal_mass_kg"],
            m_b6=c["chassis_beam_modal_mass_kg"],
            k_b4=c["front_beam_stiffness_n_per_m"],
            k_b5=c["rear_beam_stiffness_n_per_m"],
            k_b6=c["chassis_beam_stiffness_n_per_m"],
            d_b4=beta_ch * c["front_beam_stiffness_n_per_m"],
            d_b5=beta_ch * c["rear_beam_stiffness_n_per_m"],
            d_b6=beta_ch * c["chassis_beam_stiffness_n_per_m"],
            k_tor=c["chassis_torsion_stiffness_n_m_per_rad"],
            d_tor=beta_ch * c["chassis_torsion_stiffness_n_m_per_rad"],
            tau_0=c["levelling_twist_rad"],
            m_s=c["superstructure_mass_kg"],
            x_s=c["superstructure_cg_x_m"],
            z_s=c["superstructure_cg_z_m"],
            I_sx=c["superstructure_inertia_x_kg_m2"],
            I_sy=c["superstructure_inertia_y_kg_m2"],
            I_sz=c["superstructure_inertia_z_kg_m2"],
            m_cw=c["counterweight_mass_kg"],
            c_b=c["bearing_tilt_stiffness_n_m_per_rad"],
            d_b=(c["bearing_damping_s"] if self.damping else 0.0)
            * c["bearing_tilt_stiffness_n_m_per_rad"],
            m_boom=c["boom_mass_kg"],
            gamma_boom=mass_taper(
                c, c["boom_length_min_m"] if boom_length_m is None else boom_length_m
            ),
            m_head=c["boom_head_mass_kg"],
            EI_v=c["boom_bending_stiffness_vertical_n_m2"],
            EI_h=c["boom_bending_stiffness_horizontal_n_m2"],
            beta_boom=c["boom_damping_s"] if self.damping else 0.0,
            m_load=math.nan,  # load-dependent: parameter_vector
        )
        missing = set(PARAMETER_NAMES) - set(values)
        if missing:  # a derivation parameter this mapping does not know: refuse, never default
            raise KeyError(f"no value for generated parameters {sorted(missing)}")
        p = np.empty(len(PARAMETER_NAMES))
        for name, value in values.items():
            p[PARAMETER_INDEX[name]] = value
        return p
