"""Reduced models: curve II against an independent rigid body on four springs; variants exist."""

from __future__ import annotations

import numpy as np
import pytest

from model.configuration import Configuration
from model.errors import InputRangeError
from model.linearize import linearise
from model.simulation import initial_static, simulate
from model.tests import rigid_body_reference
from model.types import Scenario
from model.variants import VARIANTS, get_variant


@pytest.mark.parametrize(
    "cp", [(30.0, 30.0, 30.0, 30.0), (100.0, 100.0, 100.0, 100.0), (30.0, 80.0, 50.0, 120.0)]
)
def test_model_II_frequencies_match_rigid_body_on_four_springs(cp: tuple[float, ...]) -> None:
    cfg = Configuration(load_kg=3000.0, compressibility_mn_per_m3=cp)  # type: ignore[arg-type]
    sc = Scenario(config=cfg, boom_length_m=14.0, elevation_deg=45.0, variant="II")
    lin = linearise(sc)
    assert lin.coordinates == [0, 1, 2, 3]
    ours = lin.natural_frequencies_hz()
    reference = rigid_body_reference.natural_frequencies_hz(
        rigid_body_reference.build(cfg, initial_static(sc).q)
    )
    np.testing.assert_allclose(ours, reference, rtol=0.01)


def test_every_paper_curve_is_offered() -> None:
    assert {"full", "I", "II", "III", "IV"} <= set(VARIANTS)
    assert get_variant("III").free == frozenset(range(7))
    with pytest.raises(InputRangeError) as err:
        get_variant("V")
    assert err.value.field == "model"


def test_reduced_models_agree_with_full_model_statically() -> None:
    """Frozen coordinates sit at their static values: a static run of any variant stays there."""
    cfg = Configuration(load_kg=2000.0)
    base = Scenario(config=cfg, boom_length_m=12.0, elevation_deg=55.0)
    full = simulate(base, duration_s=2.0, sample_dt_s=0.1)
    for name in ("I", "II", "III", "IV"):
        res = simulate(
            Scenario(**{**base.__dict__, "variant": name}), duration_s=2.0, sample_dt_s=0.1
        )
        np.testing.assert_allclose(res.support_forces_n[-1], full.support_forces_n[-1], rtol=1e-6)
