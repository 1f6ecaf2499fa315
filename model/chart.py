"""Whole load charts: maximum loads over radius x boom length, in parallel worker processes."""

from __future__ import annotations

import csv
import io
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, replace

from model.errors import CraneModelError
from model.search import max_load
from model.types import LiftQuery


@dataclass(frozen=True)
class ChartCell:
    radius_m: float
    boom_length_m: float
    max_load_kg: float | None
    limit: str | None  # "lift-off", "capacity", "unstable"; None when not computed
    governing_support: str | None
    error: str | None  # e.g. radius not reachable with this boom


def cell(query: LiftQuery, radius_m: float, boom_length_m: float) -> ChartCell:
    q = replace(query, radius_m=radius_m, boom_length_m=boom_length_m)
    try:
        a = max_load(q)
    except CraneModelError as exc:
        return ChartCell(radius_m, boom_length_m, None, None, None, str(exc))
    return ChartCell(
        radius_m, boom_length_m, a.max_load_kg, a.limit, a.governing_support_name, None
    )


def load_chart(
    query: LiftQuery,
    radii_m: Sequence[float],
    boom_lengths_m: Sequence[float],
    workers: int | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> list[ChartCell]:
    """Every (radius, boom length) cell, row-major by boom length then radius."""
    tasks = [(r, b) for b in boom_lengths_m for r in radii_m]
    n_workers = workers or os.cpu_count() or 1
    results: dict[tuple[float, float], ChartCell] = {}
    if n_workers == 1:
        for r, b in tasks:
            results[(r, b)] = cell(query, r, b)
            if progress:
                progress(len(results), len(tasks))
    else:
        with ProcessPoolExecutor(max_workers=n_workers) as pool:
            futures = {pool.submit(cell, query, r, b): (r, b) for r, b in tasks}
            for fut in as_completed(futures):
                results[futures[fut]] = fut.result()
                if progress:
                    progress(len(results), len(tasks))
    return [results[t] for t in tasks]


def chart_csv(cells: Sequence[ChartCell]) -> str:
    out = io.StringIO()
    writer = csv.writer(out)
    writer.writerow(
        ["boom_length_m", "radius_m", "max_load_kg", "limit", "governing_support", "error"]
    )
    for c in cells:
        writer.writerow(
            [
                c.boom_length_m,
                c.radius_m,
                "" if c.max_load_kg is None else f"{c.max_load_kg:.0f}",
                c.limit or "",
                c.governing_support or "",
                c.error or "",
            ]
        )
    return out.getvalue()
