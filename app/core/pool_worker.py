"""One compute worker process and the parent's handle on it (stdlib and app.core.failures).

The protocol is strictly one request, one reply over a duplex pipe: the parent sends
``(fn, args)``, the child answers ``("ok", result, None)`` or ``("err", exception, traceback)``.
A job that is abandoned (timeout, cancellation) therefore makes the worker unusable: the parent
kills it and starts a fresh one instead of reading a stale reply later.
"""

from __future__ import annotations

import importlib
import os
import pickle
import signal
import traceback
from collections.abc import Callable, Sequence
from contextlib import suppress
from dataclasses import dataclass
from multiprocessing.connection import Connection
from multiprocessing.context import SpawnContext, SpawnProcess
from typing import Any, Generic, TypeVar

from app.core.failures import WorkerDied

Reply = tuple[str, Any, str | None]
R = TypeVar("R")


@dataclass(frozen=True)
class Task(Generic[R]):
    """A worker function named by its module and name, imported in the worker only.

    The web process hands the pool a ``Task`` instead of the function, so it never imports the
    module (the compiled model stays out of the web process): ``Task("model.search",
    "max_load")``. Its arguments and result cross the pipe pickled, as with a function.
    """

    module: str
    name: str

    def __call__(self, *args: Any) -> R:
        fn = getattr(importlib.import_module(self.module), self.name)
        result: R = fn(*args)
        return result


class RemoteTraceback(Exception):
    """Carries the worker's formatted traceback as the ``__cause__`` of a re-raised error."""

    def __init__(self, tb: str) -> None:
        super().__init__(tb)
        self.tb = tb

    def __str__(self) -> str:
        return f'\n"""\n{self.tb}"""'


def ping() -> int:
    """Trivial job used by warm-up and readiness checks."""
    return os.getpid()


def portable(exc: BaseException) -> BaseException:
    """``exc`` if it survives pickling, else a RuntimeError carrying its type and message.

    An exception whose ``__init__`` takes other arguments than it passes to ``super().__init__``
    pickles fine but fails to unpickle in the parent; this catches that on the worker's side.
    """
    try:
        pickle.loads(pickle.dumps(exc))
    except Exception:
        return RuntimeError(f"{type(exc).__module__}.{type(exc).__qualname__}: {exc}")
    return exc


def _worker_main(conn: Connection, preload: Sequence[str]) -> None:
    """Child-process loop. Runs until the parent sends ``None`` or closes the pipe."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    for module in preload:
        with suppress(Exception):  # an import error surfaces again on the first job
            importlib.import_module(module)
    while True:
        try:
            message = conn.recv()
        except (EOFError, OSError):
            return
        except Exception as exc:  # e.g. the job's function is not importable
            conn.send(("err", exc, traceback.format_exc()))
            continue
        if message is None:
            return
        fn, args = message
        try:
            reply: Reply = ("ok", fn(*args), None)
        except BaseException as exc:  # every failure goes back to the caller
            reply = ("err", portable(exc), traceback.format_exc())
        try:
            conn.send(reply)
        except Exception as exc:  # unpicklable result or exception
            error = RuntimeError(f"worker could not send its reply: {exc!r}")
            conn.send(("err", error, reply[2] or traceback.format_exc()))


class WorkerHandle:
    """Parent-side handle. All methods block; call them from a thread, not the event loop."""

    def __init__(self, ctx: SpawnContext, preload: Sequence[str]) -> None:
        parent_end, child_end = ctx.Pipe(duplex=True)
        self.process: SpawnProcess = ctx.Process(
            target=_worker_main,
            args=(child_end, tuple(preload)),
            daemon=True,
            name="crane-compute",
        )
        self.process.start()
        child_end.close()  # so that recv() sees EOF when the child dies
        self._conn = parent_end

    def is_alive(self) -> bool:
        return self.process.is_alive()

    def call(self, fn: Callable[..., Any], args: tuple[Any, ...]) -> Reply:
        """Send one job and wait for its reply; :class:`WorkerDied` if the child ends (crash,
        kill, hard exit) before it replies."""
        try:
            self._conn.send((fn, args))
            reply: Reply = self._conn.recv()
        except (EOFError, ConnectionError, OSError) as exc:
            self.process.join(timeout=1.0)
            raise WorkerDied(self.process.exitcode) from exc
        return reply

    def kill(self) -> None:
        """Kill the process (SIGKILL) and reap it.

        A thread blocked in :meth:`call` then gets EOF and raises :class:`WorkerDied`;
        call :meth:`close` only after that thread is done.
        """
        if self.process.is_alive():
            self.process.kill()
        self.process.join(timeout=5.0)

    def close(self) -> None:
        self._conn.close()

    def stop(self, grace_s: float = 2.0) -> None:
        """Ask an idle worker to exit; kill it if it does not within ``grace_s``."""
        with suppress(OSError, ValueError):
            self._conn.send(None)
        self.process.join(timeout=grace_s)
        self.kill()
        self.close()


def run_named(module: str, name: str, *args: Any) -> Any:
    """``Task(module, name)(*args)``, for a Dask worker (``app.core.dask_cells``): submitted by
    reference, so only the names and the plain inputs are pickled. An exception that would not
    unpickle in the web process comes back as a RuntimeError with its type and message."""
    try:
        return Task[Any](module, name)(*args)
    except Exception as exc:
        raise portable(exc) from None
