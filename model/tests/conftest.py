"""Shared fixtures of the model tests."""

from __future__ import annotations

import pytest

from model.configuration import Configuration
from model.operations import Slewing
from model.types import Scenario


@pytest.fixture(scope="session")
def paper_slewing() -> Scenario:
    """The paper's slewing case: 3 t, xi_12 = 45 deg, xi_11(0) = 0, 0.0675 1/s."""
    return Scenario(
        config=Configuration(load_kg=3000.0),
        boom_length_m=14.0,
        elevation_deg=45.0,
        operations=(Slewing(angle_deg=120.0, speed_rad_per_s=0.0675),),
    )
