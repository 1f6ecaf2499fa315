"""The telescopic boom's mass distribution follows its sections' extension.

Three nested sections of the retracted length L_min each (base, middle, tip; mass fractions
from the parameter set) telescope synchronously: extending to L moves the middle section out by
(L - L_min) / 2 and the tip section by L - L_min. Their centre of gravity, as a fraction of L,

    c(L) = [f_b L_min / 2 + f_m ((L - L_min) / 2 + L_min / 2) + f_t (L - L_min / 2)] / L,

is 0.5 retracted and falls as the boom extends (the heavy base stays at the foot). The generated
model spreads the boom's mass as mu(s) ~ 1 - gamma s over s in [0, 1], whose centre of gravity is
(1/2 - gamma/3) / (1 - gamma/2); gamma is chosen so that both agree:
gamma = (1/2 - c) / (1/3 - c/2). The first mass moment (statics) is then exact; the second
(rotary inertia) follows the taper. Set at the boom length a simulation starts with (a
telescoping motion keeps it).
"""

from __future__ import annotations

from model.crane import CraneParameters


def section_fractions(crane: CraneParameters) -> tuple[float, float, float]:
    base = crane["boom_section_mass_fraction_base"]
    middle = crane["boom_section_mass_fraction_middle"]
    return base, middle, 1.0 - base - middle


def cg_fraction(crane: CraneParameters, boom_length_m: float) -> float:
    """Centre of gravity of the boom sections from the foot, as a fraction of the length."""
    f_b, f_m, f_t = section_fractions(crane)
    l_min = crane["boom_length_min_m"]
    e = max(0.0, boom_length_m - l_min)
    moment = f_b * l_min / 2 + f_m * (e / 2 + l_min / 2) + f_t * (e + l_min / 2)
    return moment / max(boom_length_m, l_min)


def mass_taper(crane: CraneParameters, boom_length_m: float) -> float:
    """gamma of mu(s) ~ 1 - gamma s that puts the centre of gravity at cg_fraction."""
    c = cg_fraction(crane, boom_length_m)
    return max(0.0, (0.5 - c) / (1.0 / 3.0 - c / 2.0))  # 0 (uniform) when retracted
