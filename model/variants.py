"""Model variants: the full model and the paper's reduced models of Fig. 11 (curves I-IV).

A reduced model freezes coordinates at their static values; its drives are rigid (the drive
coordinates follow their reference motion exactly). In the full model the drives are compliant
servos (docs/model.md, "Drives").
"""

from __future__ import annotations

from dataclasses import dataclass

from model.errors import InputRangeError
from model.layout import DRIVEN, N

MODE_FREE, MODE_SERVO, MODE_PRESCRIBED, MODE_FROZEN = 0, 1, 2, 3


@dataclass(frozen=True)
class Variant:
    name: str
    description: str
    free: frozenset[int]  # elastic coordinates that move
    compliant_drives: bool

    def modes(self) -> list[int]:
        modes = []
        for j in range(N):
            if j in DRIVEN:
                modes.append(MODE_SERVO if self.compliant_drives else MODE_PRESCRIBED)
            elif j in self.free:
                modes.append(MODE_FREE)
            else:
                modes.append(MODE_FROZEN)
        return modes


_ELASTIC_ALL = frozenset({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 14})
VARIANTS: dict[str, Variant] = {
    v.name: v
    for v in [
        Variant("full", "all 18 coordinates; compliant drives", _ELASTIC_ALL, True),
        Variant(
            "rigid-drives",
            "all elastic coordinates with rigid drives (drive coordinates follow their profile)",
            _ELASTIC_ALL,
            False,
        ),
        Variant(
            "I",
            "Fig. 11 curve I: xi_0..xi_8 (ground, outriggers, chassis, boom); no sway; "
            "rigid bearing",
            frozenset(range(9)),
            False,
        ),
        Variant(
            "II",
            "Fig. 11 curve II: xi_0..xi_3 (rigid crane on ground and outrigger springs)",
            frozenset(range(4)),
            False,
        ),
        Variant(
            "III",
            "Fig. 11 curve III: xi_0..xi_6 (ground, outriggers and chassis beams)",
            frozenset(range(7)),
            False,
        ),
        Variant(
            "IV",
            "Fig. 11 curve IV: xi_0..xi_3, xi_7, xi_8 (ground, outriggers and boom)",
            frozenset({0, 1, 2, 3, 7, 8}),
            False,
        ),
        Variant(
            "no-sway",
            "all coordinates but the load sway (xi_9, xi_10 frozen); compliant drives",
            _ELASTIC_ALL - {9, 10},
            True,
        ),
        Variant(
            "no-horizontal-boom",
            "all coordinates but the boom's horizontal bending (xi_7 frozen); compliant drives",
            _ELASTIC_ALL - {7},
            True,
        ),
        Variant(
            "pendulum",
            "rigid crane, rigid rope: only the load sways (xi_9, xi_10); for checks",
            frozenset({9, 10}),
            False,
        ),
    ]
}


def get_variant(name: str) -> Variant:
    if name not in VARIANTS:
        raise InputRangeError("model", name, ", ".join(VARIANTS), "unknown model variant")
    return VARIANTS[name]
