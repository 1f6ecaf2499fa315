"""Settings (in-process) and the service's refusal to start with a short API key."""

from __future__ import annotations

import logging
import subprocess
import time

import pytest
from pydantic import ValidationError

from api_tests.conftest import free_port, launch, stop
from app.core.config import Settings, is_loopback
from app.core.lifespan import warn_if_exposed
from app.main import create_app

SHORT_KEY = "tooshort-123"


@pytest.fixture(autouse=True)
def _clean_env(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in ("WORKERS", "MAX_QUEUE", "API_KEYS", "CORS_ORIGINS", "LOG_LEVEL", "HOST"):
        monkeypatch.delenv(f"CRANE_{name}", raising=False)


def test_defaults() -> None:
    settings = Settings()
    assert settings.host == "127.0.0.1"
    assert settings.port == 8000
    assert settings.workers >= 1
    assert settings.max_queue == 2 * settings.workers
    assert settings.request_timeout_s == 60
    assert settings.chart_timeout_s == 900
    assert settings.cors_origins == [] and settings.api_keys == []
    assert settings.cache_size == 256
    assert not settings.auth_enabled


def test_max_queue_follows_workers(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("CRANE_WORKERS", "3")
    assert Settings().max_queue == 6
    monkeypatch.setenv("CRANE_MAX_QUEUE", "0")
    assert Settings().max_queue == 0


def test_lists_from_csv_or_json(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("CRANE_API_KEYS", " aaaaaaaaaaaaaaaa , bbbbbbbbbbbbbbbb ")
    monkeypatch.setenv("CRANE_CORS_ORIGINS", '["http://a.example", "http://b.example"]')
    settings = Settings()
    assert settings.api_keys == ["aaaaaaaaaaaaaaaa", "bbbbbbbbbbbbbbbb"]
    assert settings.cors_origins == ["http://a.example", "http://b.example"]
    assert settings.auth_enabled
    assert "aaaaaaaaaaaaaaaa" not in repr(settings)


def test_short_api_key_refused_without_echoing_it(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("CRANE_API_KEYS", f"aaaaaaaaaaaaaaaa,{SHORT_KEY}")
    with pytest.raises(ValidationError) as info:
        Settings()
    assert "at least 16" in str(info.value)
    assert SHORT_KEY not in str(info.value)


def test_log_level_case_insensitive(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("CRANE_LOG_LEVEL", "debug")
    assert Settings().log_level == "DEBUG"
    monkeypatch.setenv("CRANE_LOG_LEVEL", "chatty")
    with pytest.raises(ValidationError):
        Settings()


@pytest.mark.parametrize(
    ("host", "loopback"),
    [
        ("127.0.0.1", True),
        ("127.3.4.5", True),
        ("::1", True),
        ("[::1]", True),
        ("localhost", True),
        ("0.0.0.0", False),
        ("192.0.2.7", False),
        ("crane.local", False),
    ],
)
def test_is_loopback(host: str, loopback: bool) -> None:
    assert is_loopback(host) is loopback


def test_loud_warning_when_exposed_without_keys(caplog: pytest.LogCaptureFixture) -> None:
    with caplog.at_level(logging.WARNING, logger="app.lifespan"):
        warn_if_exposed(Settings(host="0.0.0.0"))
    assert any("SECURITY" in r.getMessage() for r in caplog.records)
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="app.lifespan"):
        warn_if_exposed(Settings(host="0.0.0.0", api_keys=["k" * 16]))
        warn_if_exposed(Settings(host="127.0.0.1"))
    assert not caplog.records


def test_test_routes_only_with_flag() -> None:
    paths = create_app(Settings(enable_test_routes=False)).openapi()["paths"]
    assert not any(p.startswith("/v1/_test") for p in paths)
    assert "/v1/jobs/{job_id}" in paths
    with_flag = create_app(Settings(enable_test_routes=True)).openapi()["paths"]
    assert "/v1/_test/compute" in with_flag


@pytest.mark.slow
def test_service_refuses_to_start_with_short_key(tmp_path_factory: pytest.TempPathFactory) -> None:
    log_path = tmp_path_factory.mktemp("refuse") / "server.log"
    process = launch({"CRANE_API_KEYS": SHORT_KEY}, log_path, free_port())
    try:
        deadline = time.monotonic() + 20
        while process.poll() is None and time.monotonic() < deadline:
            time.sleep(0.1)
        assert process.poll() not in (None, 0)
    except subprocess.TimeoutExpired:  # pragma: no cover - bounded above
        pytest.fail("server did not exit")
    finally:
        stop(process)
    text = log_path.read_text(errors="replace")
    assert "at least 16" in text
    assert SHORT_KEY not in text
