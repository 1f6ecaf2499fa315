"""The code version every answer carries is the project's version."""

from __future__ import annotations

import tomllib
from pathlib import Path

from model.version import CODE_VERSION, versions


def test_code_version_is_the_project_version() -> None:
    pyproject = Path(__file__).resolve().parents[2] / "pyproject.toml"
    assert tomllib.loads(pyproject.read_text())["project"]["version"] == CODE_VERSION
    assert versions("c", "p", "full")["code_version"] == CODE_VERSION
