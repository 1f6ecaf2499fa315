"""The work the compute workers do, named (``Task``) so the web process never imports it.

``MAX_LOAD`` is the model's own search; the simulation tasks lay out time histories
(``app.services.simulation``). Every worker imports ``PRELOAD`` when it starts.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from app.core.pool_worker import Task
from model.types import MaxLoadAnswer, Scenario


@dataclass(frozen=True)
class SimulationRun:
    """A scenario and the sampling asked for (``duration_s`` None: motion plus run-out)."""

    scenario: Scenario
    duration_s: float | None
    sample_interval_s: float


MAX_LOAD: Task[MaxLoadAnswer] = Task("model.search", "max_load")
CAPACITY_AROUND: Task[Any] = Task("model.capacity_around", "capacity_around")
SIMULATION_JSON: Task[dict[str, Any]] = Task("app.services.simulation", "simulation_json")
SIMULATION_CSV: Task[str] = Task("app.services.simulation", "simulation_csv")
SIMULATION_PLOT: Task[bytes] = Task("app.services.simulation", "simulation_plot")
MODEL_INFO: Task[dict[str, Any]] = Task("app.services.simulation", "model_info")
PRELOAD = ("model.search", "app.services.simulation")
