"""Cranes, ground classes, model variants, and the model identity in /readyz."""

from __future__ import annotations

import httpx
import pytest

from api_tests.conftest import PAPER_SLEWING


def test_crane_catalogue(client: httpx.Client) -> None:
    response = client.get("/v1/cranes")
    assert response.status_code == 200
    cranes = {c["id"]: c for c in response.json()}
    assert "ad16-class" in cranes
    for crane in cranes.values():
        assert set(crane) == {"id", "name", "version", "description"}
        assert crane["name"] and crane["version"] and crane["description"]


def test_crane_parameters_have_value_unit_and_source(client: httpx.Client) -> None:
    response = client.get("/v1/cranes/ad16-class")
    assert response.status_code == 200
    crane = response.json()
    assert crane["id"] == "ad16-class"
    parameters = crane["parameters"]
    assert len(parameters) > 20
    for name, entry in parameters.items():
        assert set(entry) == {"value", "unit", "source"}, name
        assert isinstance(entry["value"], int | float) and entry["unit"] and entry["source"]
    low = parameters["boom_length_min_m"]["value"]
    high = parameters["boom_length_max_m"]["value"]
    assert low < 14.0 < high  # the paper's boom length is within the crane's range
    assert parameters["slewing_speed_default_rad_per_s"]["unit"] == "rad/s"


def test_unknown_crane_is_404_json(client: httpx.Client) -> None:
    response = client.get("/v1/cranes/no-such-crane")
    assert response.status_code == 404
    body = response.json()
    assert body["error"] == "not_found" and "ad16-class" in body["detail"]


def test_ground_classes(client: httpx.Client) -> None:
    response = client.get("/v1/ground-classes")
    assert response.status_code == 200
    classes = {g["name"]: g for g in response.json()}
    assert "stiff clay" in classes
    for g in classes.values():
        assert g["allowable_kpa"] > 0 and g["compressibility_mn_per_m3"] > 0
        c_min, c_max = g["compressibility_range_mn_per_m3"]
        assert c_min == pytest.approx(g["compressibility_mn_per_m3"] / 2)
        assert c_max == pytest.approx(g["compressibility_mn_per_m3"] * 2)
        assert g["within_validated_range"] is (c_min >= 10.0 and c_max <= 250.0) and g["source"]
    # Bowles' Table 9-1: clay below 200 kPa 12-24 MN/m3, 200-800 kPa 24-48; stiff clay at
    # 196 kPa sits on the boundary and its range spans both rows (within 3 %)
    c_min, c_max = classes["stiff clay"]["compressibility_range_mn_per_m3"]
    assert c_min <= 12.0 and c_max >= 0.97 * 48.0


def test_model_variants(client: httpx.Client) -> None:
    response = client.get("/v1/models")
    assert response.status_code == 200
    variants = {v["name"]: v for v in response.json()}
    assert {"full", "I", "II", "III", "IV"} <= set(variants)
    assert all(v["description"] for v in variants.values())
    assert len(variants["full"]["free_coordinates"]) > len(variants["II"]["free_coordinates"])


def test_readyz_reports_the_real_model(client: httpx.Client) -> None:
    response = client.get("/readyz")
    assert response.status_code == 200, response.text
    model = response.json()["model"]
    assert len(model["model_inputs_sha256"]) == 64
    # which compiled build the workers run (a local build here: four lanes with AVX, else two)
    assert model["native_build"] in ("_crane", "_crane_v3") and model["lanes"] in (2, 4)
    cranes = {c["id"]: c["parameter_set_version"] for c in model["cranes"]}
    listed = {c["id"]: c["version"] for c in client.get("/v1/cranes").json()}
    assert cranes == listed
    answer = client.post("/v1/max-load", json=PAPER_SLEWING).json()
    versions = answer["versions"]
    assert versions["model_inputs_sha256"] == model["model_inputs_sha256"]
    assert versions["code_version"] == model["code_version"]
    assert cranes[versions["crane_id"]] == versions["parameter_set_version"]
