"""Service settings, read from ``CRANE_*`` environment variables."""

from __future__ import annotations

import ipaddress
import json
import os
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BeforeValidator, Field, field_validator, model_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

MIN_API_KEY_LENGTH = 16

LogLevel = Literal["DEBUG", "INFO", "WARNING", "ERROR", "CRITICAL"]


def _split_list(value: Any) -> Any:
    """Accept a JSON list (``'["a", "b"]'``) or a comma-separated string (``'a,b'``)."""
    if isinstance(value, str):
        text = value.strip()
        if text.startswith("["):
            return json.loads(text)
        return [item.strip() for item in text.split(",") if item.strip()]
    return value


def _upper(value: Any) -> Any:
    return value.upper() if isinstance(value, str) else value


StrList = Annotated[list[str], NoDecode, BeforeValidator(_split_list)]


def _default_workers() -> int:
    return os.cpu_count() or 1


def _default_max_queue(data: dict[str, Any]) -> int:
    workers = data.get("workers")
    return 2 * (workers if isinstance(workers, int) else _default_workers())


class Settings(BaseSettings):
    """All knobs of the service. Every field ``name`` is read from ``CRANE_NAME``."""

    model_config = SettingsConfigDict(
        env_prefix="CRANE_",
        extra="ignore",
        hide_input_in_errors=True,  # never echo an API key into a log or traceback
        validate_default=True,
    )

    host: str = Field(default="127.0.0.1", description="Bind address (python -m app).")
    port: int = Field(default=8000, ge=1, le=65535)
    workers: int = Field(default_factory=_default_workers, ge=1, le=256)
    max_queue: int = Field(
        default_factory=_default_max_queue,
        ge=0,
        description="Compute jobs allowed to wait for a worker; beyond this requests get 503.",
    )
    request_timeout_s: float = Field(default=60.0, gt=0, le=3600)
    chart_timeout_s: float = Field(default=900.0, gt=0, le=86400)
    cors_origins: StrList = Field(default_factory=list)
    api_keys: StrList = Field(default_factory=list, repr=False)
    cache_size: int = Field(default=256, ge=0)
    jobs_max_finished: int = Field(default=100, ge=1, description="Finished jobs kept.")
    jobs_max_active: int = Field(default=16, ge=1, description="Unfinished jobs allowed.")
    max_body_bytes: int = Field(default=1_048_576, ge=1024, description="Request body limit.")
    log_level: Annotated[LogLevel, BeforeValidator(_upper)] = "INFO"
    allow_open: bool = Field(
        default=False,
        description="Serve a non-loopback host without API keys (CRANE_ALLOW_OPEN=1): only "
        "behind a proxy that authenticates.",
    )
    body_timeout_s: float = Field(
        default=30.0, gt=0, le=600, description="Longest wait for the rest of a request body."
    )
    data_dir: Path = Field(
        default=Path("var"), description="Where the embedded SQLite database lives."
    )
    database_url: str | None = Field(
        default=None,
        repr=False,  # may hold a password
        description="SQLAlchemy URL of the advice and job database (postgresql://... uses "
        "psycopg 3); default: SQLite at <data_dir>/crane.sqlite3.",
    )
    retention_days: float | None = Field(
        default=None,
        gt=0,
        description="Advice records and finished jobs older than this are "
        "deleted (the only deletion); default: kept forever.",
    )
    interactive_workers: int = Field(
        default=1,
        ge=0,
        description="Workers chart jobs never use (all jobs together): kept "
        "for interactive requests. At most workers - 1.",
    )
    dask_scheduler: str | None = Field(
        default=None,
        description="Address of a Dask distributed scheduler (tcp://host:8786): chart jobs' "
        "cells run on its workers; default: on the local compute pool.",
    )
    cell_retries: int = Field(
        default=1, ge=0, le=3, description="Retries of a chart cell whose worker died."
    )

    @field_validator("dask_scheduler", mode="before")
    @classmethod
    def _blank_is_none(cls, value: Any) -> Any:
        return None if isinstance(value, str) and not value.strip() else value

    @field_validator("api_keys")
    @classmethod
    def _keys_long_enough(cls, keys: list[str]) -> list[str]:
        for index, key in enumerate(keys):
            if len(key) < MIN_API_KEY_LENGTH:
                raise ValueError(
                    f"API key #{index + 1} has {len(key)} characters; "
                    f"at least {MIN_API_KEY_LENGTH} are required"
                )
        return keys

    @model_validator(mode="after")
    def _not_open_by_accident(self) -> Settings:
        if not self.api_keys and not is_loopback(self.host) and not self.allow_open:
            raise ValueError(
                f"CRANE_HOST={self.host} is not a loopback address and CRANE_API_KEYS is empty: "
                "the API would be open to anyone who can reach this host. Set CRANE_API_KEYS "
                "(comma-separated, each at least 16 characters), or CRANE_ALLOW_OPEN=1 if a "
                "proxy in front authenticates."
            )
        return self

    @property
    def auth_enabled(self) -> bool:
        return bool(self.api_keys)

    @property
    def database(self) -> str:
        """The SQLAlchemy URL in use (``postgresql://`` is given the psycopg 3 driver)."""
        url = self.database_url or f"sqlite:///{self.data_dir / 'crane.sqlite3'}"
        for prefix in ("postgresql://", "postgres://"):
            if url.startswith(prefix):
                return "postgresql+psycopg://" + url[len(prefix) :]
        return url


def is_loopback(host: str) -> bool:
    """True for ``localhost`` and loopback IP literals (127.0.0.0/8, ::1)."""
    if host.lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


@lru_cache
def get_settings() -> Settings:
    return Settings()
