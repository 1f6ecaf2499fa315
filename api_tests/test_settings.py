"""Settings (in-process) and the service's refusal to start with a short API key."""

from __future__ import annotations

import subprocess
import time
from pathlib import Path

import pytest
from pydantic import ValidationError

from api_tests.conftest import free_port, launch, stop
from api_tests.harness import build_app
from app.core.config import Settings, is_loopback
from app.main import create_app

SHORT_KEY = "tooshort-123"


@pytest.fixture(autouse=True)
def _clean_env(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in (
        "WORKERS",
        "MAX_QUEUE",
        "API_KEYS",
        "CORS_ORIGINS",
        "LOG_LEVEL",
        "HOST",
        "ALLOW_OPEN",
    ):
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


def test_refuses_a_public_host_without_keys(monkeypatch: pytest.MonkeyPatch) -> None:
    with pytest.raises(ValidationError) as info:
        Settings(host="0.0.0.0")
    assert "CRANE_API_KEYS" in str(info.value) and "CRANE_ALLOW_OPEN" in str(info.value)
    assert Settings(host="0.0.0.0", api_keys=["k" * 16]).auth_enabled
    assert Settings(host="0.0.0.0", allow_open=True).host == "0.0.0.0"
    assert Settings(host="127.0.0.1").host == "127.0.0.1"
    monkeypatch.setenv("CRANE_HOST", "192.0.2.7")
    with pytest.raises(ValidationError):
        Settings()
    monkeypatch.setenv("CRANE_ALLOW_OPEN", "1")
    assert Settings().allow_open


def test_test_routes_only_in_the_test_app() -> None:
    paths = create_app(Settings()).openapi()["paths"]
    assert not any(p.startswith("/v1/_test") for p in paths)
    assert "/v1/jobs/{job_id}" in paths
    assert "/v1/_test/compute" in build_app().openapi()["paths"]


def test_nothing_test_only_in_the_package() -> None:
    import app

    package = Path(app.__file__).parent
    sources = "\n".join(p.read_text() for p in package.rglob("*.py"))
    for marker in ("_test", "os._exit", "enable_test_routes", "api_tests"):
        assert marker not in sources, marker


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
