"""``python -m app``: run the service with host/port/log level from the CRANE_* settings."""

from __future__ import annotations

import uvicorn

from app.core.config import get_settings


def main() -> None:
    settings = get_settings()
    uvicorn.run(
        "app.main:serve",
        factory=True,
        host=settings.host,
        port=settings.port,
        log_level=settings.log_level.lower(),
        access_log=False,  # app.core.logging writes one JSON line per request
        workers=1,  # one process: parallelism comes from the compute pool (CRANE_WORKERS)
        timeout_keep_alive=5,
        h11_max_incomplete_event_size=16 * 1024,  # request line and headers
    )


if __name__ == "__main__":
    main()
