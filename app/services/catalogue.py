"""What the web process knows about the model without loading it (light model modules only,
never the compiled model: import contract in pyproject.toml): the shipped cranes, ground
classes and variants, and the identity of the model."""

from __future__ import annotations

from typing import Any

from model.crane import DEFAULT_CRANE_ID, CraneParameters, catalogue, get_crane
from model.ground import GROUND_CLASSES
from model.layout import COORDINATES, INPUTS_SHA256, SUPPORT_NAMES
from model.variants import VARIANTS
from model.version import CODE_VERSION
from model.version import versions as model_versions

CRANES: dict[str, CraneParameters] = catalogue()
CRANE_IDS: tuple[str, ...] = tuple(CRANES)
GROUND_CLASS_NAMES: tuple[str, ...] = tuple(GROUND_CLASSES)
VARIANT_NAMES: tuple[str, ...] = tuple(VARIANTS)
SUPPORT_IDS: tuple[str, ...] = tuple(f"S{i}" for i in range(len(SUPPORT_NAMES)))
COORDINATE_NAMES: tuple[str, ...] = tuple(name for name, _, _ in COORDINATES)  # xi_0, ...
CACHE_VERSION = "|".join([f"inputs={INPUTS_SHA256}"] + [f"{c.crane_id}@{c.version}" for c in
                                                        CRANES.values()])  # fmt: skip
"""Changes whenever a cached answer could: compiled model inputs or any parameter set."""


def support_id(index: int | None) -> str | None:
    return None if index is None else f"S{index}"


def versions(crane_id: str, variant: str) -> dict[str, str]:
    """The ``versions`` block of an answer: the model's own (``model.version.versions``)."""
    crane = get_crane(crane_id)
    return model_versions(crane.crane_id, crane.version, variant)


def model_identity() -> dict[str, Any]:
    return {
        "name": "truck-crane dynamic model, 18 generalized coordinates (Mijailovic)",
        "version": CODE_VERSION,
        "code_version": CODE_VERSION,
        "model_inputs_sha256": INPUTS_SHA256,
        "default_crane": DEFAULT_CRANE_ID,
        "cranes": [
            {"id": c.crane_id, "name": c.name, "parameter_set_version": c.version}
            for c in CRANES.values()
        ],
        "variants": list(VARIANTS),
    }


def ground_classes() -> list[dict[str, Any]]:
    return [
        {
            "name": g.name,
            "allowable_kpa": g.allowable_kpa,
            "compressibility_mn_per_m3": g.compressibility_mn_per_m3,
            "compressibility_range_mn_per_m3": list(g.compressibility_range_mn_per_m3),
            "within_validated_range": g.may_stand_alone,
            "source": g.source,
        }
        for g in GROUND_CLASSES.values()
    ]


def band_schema() -> dict[str, Any]:
    """The banded parameters of the shipped cranes with their bands, for the OpenAPI."""
    bands: dict[str, tuple[float, float]] = {}
    for crane in CRANES.values():
        for name, (lo, hi, _) in crane.bands.items():
            old = bands.get(name, (lo, hi))
            bands[name] = (min(lo, old[0]), max(hi, old[1]))
    properties = {
        name: {"type": "number", "minimum": lo, "maximum": hi}
        for name, (lo, hi) in sorted(bands.items())
    }
    return {"properties": properties, "additionalProperties": False}


def variant_summaries() -> list[dict[str, Any]]:
    return [
        {
            "name": v.name,
            "description": v.description,
            "free_coordinates": [f"xi_{i}" for i in sorted(v.free)],
            "compliant_drives": v.compliant_drives,
        }
        for v in VARIANTS.values()
    ]
